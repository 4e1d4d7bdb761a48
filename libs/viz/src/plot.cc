#include "motid/viz/plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "canvas.h"
#include "motid/core/error.h"
#include "ticks.h"

namespace motid {
namespace {

using internal::Canvas;
using internal::TextSize;
using internal::Vec2;

constexpr int kSupersample = 2;
constexpr int kMinWidth = 200;
constexpr int kMinHeight = 150;

constexpr Color kTextColor{25, 25, 25};
constexpr Color kAxisColor{70, 70, 70};
constexpr Color kGridColor{224, 224, 224};
constexpr Color kMinorGridColor{240, 240, 240};
constexpr Color kLegendBorder{200, 200, 200};

// Font scales and stroke thicknesses of FONT_HERSHEY_SIMPLEX [px].
constexpr double kTickFont = 0.45, kTickStroke = 1.0;
constexpr double kExponentFont = 0.36;
constexpr double kLabelFont = 0.52, kLabelStroke = 1.1;
constexpr double kTitleFont = 0.64, kTitleStroke = 1.5;
constexpr double kLegendFont = 0.45, kLegendStroke = 1.0;
constexpr double kTickLength = 5.0;

double Axis(bool log, double v) { return log ? std::log10(v) : v; }

std::string Describe(const PlotSeries& s, std::size_t index) {
  return s.label.empty() ? "series #" + std::to_string(index)
                         : "series #" + std::to_string(index) + " '" + s.label + "'";
}

std::string FormatValue(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void CheckInputs(const std::vector<PlotSeries>& series, const PlotOptions& options,
                 const std::string& context) {
  std::string why;
  if (!options.IsValid(&why)) throw Error(context + ": " + why);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const PlotSeries& s = series[i];
    if (s.x.size() != s.y.size())
      throw Error(context + ": " + Describe(s, i) + " has " + std::to_string(s.x.size()) +
                  " x values but " + std::to_string(s.y.size()) + " y values");
    if (!(s.line_width > 0.0) || !std::isfinite(s.line_width) || !(s.marker_radius > 0.0) ||
        !std::isfinite(s.marker_radius))
      throw Error(context + ": " + Describe(s, i) +
                  " needs a positive, finite line_width and marker_radius");
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (options.log_x && std::isfinite(s.x[k]) && s.x[k] <= 0.0)
        throw Error(context + ": " + Describe(s, i) + " has x[" + std::to_string(k) +
                    "] = " + FormatValue(s.x[k]) + ", not positive, on a logarithmic x axis");
      if (options.log_y && std::isfinite(s.y[k]) && s.y[k] <= 0.0)
        throw Error(context + ": " + Describe(s, i) + " has y[" + std::to_string(k) +
                    "] = " + FormatValue(s.y[k]) + ", not positive, on a logarithmic y axis");
    }
  }
}

struct Extent {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    min = std::min(min, v);
    max = std::max(max, v);
  }
  bool empty() const { return !(min <= max); }
};

// The automatic range of an axis: the data, padded by `pad` of its span (in log10 units on a
// logarithmic axis); a single value is widened.
AxisRange AutoRange(const Extent& e, bool log, double pad) {
  if (e.empty()) return log ? AxisRange{1.0, 10.0} : AxisRange{0.0, 1.0};
  double lo = Axis(log, e.min), hi = Axis(log, e.max);
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {
    const double half = log ? 0.5 : (lo == 0.0 ? 1.0 : 0.1 * std::abs(lo));
    lo -= half;
    hi += half;
  } else {
    const double d = pad * (hi - lo);
    lo -= d;
    hi += d;
  }
  return log ? AxisRange{std::pow(10.0, lo), std::pow(10.0, hi)} : AxisRange{lo, hi};
}

internal::AxisTicks Ticks(const AxisRange& r, bool log, int max_ticks) {
  return log ? internal::LogTicks(r.min, r.max, max_ticks)
             : internal::LinearTicks(r.min, r.max, max_ticks);
}

double TickLabelWidth(const internal::Tick& t) {
  double w = Canvas::MeasureText(t.mantissa, kTickFont, kTickStroke).width;
  if (!t.exponent.empty()) w += 1.0 + Canvas::MeasureText(t.exponent, kExponentFont, 1.0).width;
  return w;
}

// Draws a tick label whose box is anchored at `anchor`: (0, 0.5) left-centre, (0.5, 0) top-centre,
// (1, 0.5) right-centre and so on, in units of the label's width and cap height.
void DrawTickLabel(Canvas* canvas, const internal::Tick& t, const Vec2& anchor, double ax,
                   double ay) {
  const TextSize m = Canvas::MeasureText(t.mantissa, kTickFont, kTickStroke);
  const double raise = t.exponent.empty() ? 0.0 : 0.55 * m.ascent;
  const double height = m.ascent + raise * 0.6;
  const double width = TickLabelWidth(t);
  const double x = anchor.x() - ax * width;
  const double baseline = anchor.y() - ay * height + height;
  canvas->Text(t.mantissa, {x, baseline}, kTickFont, kTextColor, kTickStroke);
  if (!t.exponent.empty())
    canvas->Text(t.exponent, {x + m.width + 1.0, baseline - raise}, kExponentFont, kTextColor, 1.0);
}

struct Layout {
  PlotLayout plot;
  internal::AxisTicks x_ticks, y_ticks;
};

// Margins and ticks. Vertical margins are fixed by the fonts; the left margin depends on the y
// tick labels, which depend on the height of the data area.
Layout ComputeLayout(const PlotOptions& o, const AxisRange& xr, const AxisRange& yr) {
  const TextSize tick = Canvas::MeasureText("0", kTickFont, kTickStroke);
  const TextSize label = Canvas::MeasureText("Ag", kLabelFont, kLabelStroke);
  const TextSize title = Canvas::MeasureText("Ag", kTitleFont, kTitleStroke);
  const double top = o.title.empty() ? 16.0 : 14.0 + title.height() + 14.0;
  double bottom = kTickLength + 6.0 + tick.ascent + 10.0;
  if (!o.x_label.empty()) bottom += label.height() + 8.0;
  const double plot_h = o.height - top - bottom;

  Layout l;
  l.y_ticks = Ticks(yr, o.log_y, std::max(2, static_cast<int>(plot_h / 55.0) + 1));
  double y_label_w = 0.0;
  for (const internal::Tick& t : l.y_ticks.major)
    y_label_w = std::max(y_label_w, TickLabelWidth(t));
  double left = 12.0 + y_label_w + 6.0 + kTickLength;
  if (!o.y_label.empty()) left += label.height() + 12.0;
  const double right = 22.0;
  const double plot_w = o.width - left - right;

  // As many x ticks as fit with a gap of 2 em between labels.
  for (int n = std::max(2, static_cast<int>(plot_w / 90.0) + 1); n >= 2; --n) {
    l.x_ticks = Ticks(xr, o.log_x, n);
    double widest = 0.0;
    for (const internal::Tick& t : l.x_ticks.major) widest = std::max(widest, TickLabelWidth(t));
    const double spacing = plot_w / std::max<std::size_t>(1, l.x_ticks.major.size());
    if (widest + 2.0 * tick.ascent <= spacing) break;
  }

  // Minor grid lines only where decades are far enough apart to tell them from the major ones.
  auto decade_px = [](const AxisRange& r, double px) {
    return px / (std::log10(r.max) - std::log10(r.min));
  };
  if (o.log_y && decade_px(yr, plot_h) < 70.0) l.y_ticks.minor.clear();
  if (o.log_x && decade_px(xr, plot_w) < 70.0) l.x_ticks.minor.clear();

  // Frame edges at pixel centres, so that 1 px lines are crisp.
  l.plot.data_box = {std::floor(left) + 0.5, std::floor(top) + 0.5,
                     std::floor(o.width - right) + 0.5, std::floor(o.height - bottom) + 0.5};
  l.plot.x_range = xr;
  l.plot.y_range = yr;
  l.plot.log_x = o.log_x;
  l.plot.log_y = o.log_y;
  return l;
}

// Pixel polylines of a series, split at gaps.
std::vector<std::vector<Vec2>> Runs(const PlotSeries& s, const PlotLayout& l) {
  std::vector<std::vector<Vec2>> runs(1);
  for (std::size_t k = 0; k < s.x.size(); ++k) {
    if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
      if (!runs.back().empty()) runs.emplace_back();
      continue;
    }
    runs.back().emplace_back(l.ToPixelX(s.x[k]), l.ToPixelY(s.y[k]));
  }
  if (runs.back().empty()) runs.pop_back();
  return runs;
}

void DrawSeries(Canvas* canvas, const PlotSeries& s, Color color, const PlotLayout& l) {
  for (const std::vector<Vec2>& run : Runs(s, l)) {
    if (s.style == LineStyle::kMarkers) {
      for (const Vec2& p : run) canvas->FillCircle(p, s.marker_radius, color);
    } else if (run.size() == 1) {
      canvas->FillCircle(run[0], s.line_width, color);  // an isolated sample stays visible
    } else {
      canvas->Polyline(run, color, s.line_width, s.style == LineStyle::kDashed);
    }
  }
}

struct LegendEntry {
  const PlotSeries* series;
  Color color;
};

// Number of data samples (and points along segments, every ~4 px) inside `box`.
int CountCovered(const std::vector<std::vector<std::vector<Vec2>>>& runs, const PixelBox& box) {
  int count = 0;
  for (const auto& series_runs : runs)
    for (const std::vector<Vec2>& run : series_runs)
      for (std::size_t k = 0; k < run.size(); ++k) {
        if (box.Contains(run[k].x(), run[k].y())) ++count;
        if (k + 1 < run.size()) {
          const Vec2 d = run[k + 1] - run[k];
          const int steps = std::min(200, static_cast<int>(d.norm() / 4.0));
          for (int j = 1; j < steps; ++j) {
            const Vec2 p = run[k] + (static_cast<double>(j) / steps) * d;
            if (box.Contains(p.x(), p.y())) ++count;
          }
        }
      }
  return count;
}

struct Legend {
  PixelBox box;  // empty: no legend
  int rows = 0;
  double column_w = 0.0, row_h = 0.0, pad = 8.0, sample = 28.0, gap = 8.0;
};

// Size and place the legend; kAuto takes the inner corner covering the fewest data points and
// reference lines.
Legend PlaceLegend(const std::vector<LegendEntry>& entries, const std::vector<PlotSeries>& series,
                   const PlotOptions& o, const PlotLayout& l) {
  Legend g;
  if (entries.empty() || o.legend == LegendPosition::kNone) return g;
  const TextSize text = Canvas::MeasureText("Ag", kLegendFont, kLegendStroke);
  const double inset = 10.0;
  g.row_h = std::max(text.height() + 7.0, 16.0);
  double text_w = 0.0;
  for (const LegendEntry& e : entries)
    text_w =
        std::max(text_w, Canvas::MeasureText(e.series->label, kLegendFont, kLegendStroke).width);
  const int n = static_cast<int>(entries.size());
  const int max_rows =
      std::max(1, static_cast<int>((l.data_box.height() - 2.0 * inset - 2.0 * g.pad) / g.row_h));
  const int columns = (n + max_rows - 1) / max_rows;
  g.rows = (n + columns - 1) / columns;
  g.column_w = g.sample + g.gap + text_w + 14.0;
  const double w = 2.0 * g.pad + columns * g.column_w - 14.0;
  const double h = 2.0 * g.pad + g.rows * g.row_h - 4.0;

  const PixelBox& d = l.data_box;
  const double left = d.left + inset, right = d.right - inset;
  const double top = d.top + inset, bottom = d.bottom - inset;
  const std::array<std::pair<LegendPosition, PixelBox>, 4> corners = {{
      {LegendPosition::kTopRight, {right - w, top, right, top + h}},
      {LegendPosition::kTopLeft, {left, top, left + w, top + h}},
      {LegendPosition::kBottomRight, {right - w, bottom - h, right, bottom}},
      {LegendPosition::kBottomLeft, {left, bottom - h, left + w, bottom}},
  }};
  PixelBox box = corners[0].second;
  if (o.legend == LegendPosition::kAuto) {
    std::vector<std::vector<std::vector<Vec2>>> runs;
    for (const PlotSeries& s : series) runs.push_back(Runs(s, l));
    for (const ReferenceLine& r : o.reference_lines)
      runs.push_back({{{d.left, l.ToPixelY(r.y)}, {d.right, l.ToPixelY(r.y)}}});
    int best = std::numeric_limits<int>::max();
    for (const auto& [position, candidate] : corners) {
      const int covered = CountCovered(runs, candidate);
      if (covered < best) {
        best = covered;
        box = candidate;
      }
    }
  } else {
    for (const auto& [position, candidate] : corners)
      if (position == o.legend) box = candidate;
  }
  g.box = {std::floor(box.left) + 0.5, std::floor(box.top) + 0.5, std::floor(box.right) + 0.5,
           std::floor(box.bottom) + 0.5};
  return g;
}

void DrawLegend(Canvas* canvas, const std::vector<LegendEntry>& entries, const Legend& g) {
  if (g.box.empty()) return;
  const TextSize text = Canvas::MeasureText("Ag", kLegendFont, kLegendStroke);
  canvas->FillRect(g.box, kColorWhite);
  canvas->StrokeRect(g.box, kLegendBorder, 1.0);
  for (int k = 0; k < static_cast<int>(entries.size()); ++k) {
    const LegendEntry& e = entries[k];
    const double x = g.box.left + g.pad + (k / g.rows) * g.column_w;
    const double yc = g.box.top + g.pad + (k % g.rows) * g.row_h + 0.5 * (g.row_h - 4.0);
    const PlotSeries& s = *e.series;
    if (s.style == LineStyle::kMarkers) {
      canvas->FillCircle({x + 0.5 * g.sample, yc}, s.marker_radius, e.color);
    } else {
      canvas->Polyline({{x, yc}, {x + g.sample, yc}}, e.color, std::min(s.line_width, 4.0),
                       s.style == LineStyle::kDashed);
    }
    canvas->Text(s.label, {x + g.sample + g.gap, yc + 0.5 * text.ascent}, kLegendFont, kTextColor,
                 kLegendStroke);
  }
}

bool Overlap(const PixelBox& a, const PixelBox& b) {
  return !a.empty() && !b.empty() && a.left < b.right && b.left < a.right && a.top < b.bottom &&
         b.top < a.bottom;
}

// The label of a reference line at its right end, or at its left end if the legend is there.
void DrawReferenceLabel(Canvas* canvas, const ReferenceLine& r, const PlotLayout& l,
                        const PixelBox& legend) {
  if (r.label.empty()) return;
  const double y = l.ToPixelY(r.y);
  if (y < l.data_box.top || y > l.data_box.bottom) return;
  const TextSize t = Canvas::MeasureText(r.label, kLegendFont, kLegendStroke);
  // Above the line, or below it when it runs along the top of the frame.
  double baseline = y - 5.0;
  if (baseline - t.ascent < l.data_box.top + 2.0) baseline = y + 5.0 + t.ascent;
  auto box_at = [&](double x) {
    return PixelBox{x - 3.0, baseline - t.ascent - 3.0, x + t.width + 3.0,
                    baseline + t.descent + 1.0};
  };
  double x = l.data_box.right - 8.0 - t.width;
  if (Overlap(box_at(x), legend)) x = l.data_box.left + 8.0;
  canvas->FillRect(box_at(x), kColorWhite);
  canvas->Text(r.label, {x, baseline}, kLegendFont, r.color, kLegendStroke);
}

Image RenderPlotImpl(const std::vector<PlotSeries>& series, const PlotOptions& o,
                     const std::string& context, PlotLayout* layout_out) {
  CheckInputs(series, o, context);

  bool any_markers = false;
  Extent ex, ey;
  for (const PlotSeries& s : series) {
    any_markers = any_markers || s.style == LineStyle::kMarkers;
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      ex.Add(s.x[k]);
      ey.Add(s.y[k]);
    }
  }
  for (const ReferenceLine& r : o.reference_lines) ey.Add(r.y);
  const AxisRange xr = o.x_range ? *o.x_range : AutoRange(ex, o.log_x, any_markers ? 0.03 : 0.0);
  const AxisRange yr = o.y_range ? *o.y_range : AutoRange(ey, o.log_y, 0.06);

  const Layout layout = ComputeLayout(o, xr, yr);
  const PlotLayout& l = layout.plot;
  const PixelBox& d = l.data_box;
  Canvas canvas(o.width, o.height, kColorWhite, kSupersample);

  // Grid.
  canvas.SetClip(d);
  for (const double v : layout.x_ticks.minor)
    canvas.Line({l.ToPixelX(v), d.top}, {l.ToPixelX(v), d.bottom}, kMinorGridColor, 1.0);
  for (const double v : layout.y_ticks.minor)
    canvas.Line({d.left, l.ToPixelY(v)}, {d.right, l.ToPixelY(v)}, kMinorGridColor, 1.0);
  auto snap = [](double v) { return std::floor(v) + 0.5; };
  for (const internal::Tick& t : layout.x_ticks.major)
    canvas.Line({snap(l.ToPixelX(t.value)), d.top}, {snap(l.ToPixelX(t.value)), d.bottom},
                kGridColor, 1.0);
  for (const internal::Tick& t : layout.y_ticks.major)
    canvas.Line({d.left, snap(l.ToPixelY(t.value))}, {d.right, snap(l.ToPixelY(t.value))},
                kGridColor, 1.0);

  // Reference lines, then the data on top.
  for (const ReferenceLine& r : o.reference_lines) {
    const double y = l.ToPixelY(r.y);
    canvas.Polyline({{d.left, y}, {d.right, y}}, r.color, 1.5, r.dashed);
  }
  std::vector<LegendEntry> entries;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const PlotSeries& s = series[i];
    const Color color = s.color ? *s.color : SeriesColor(static_cast<int>(i));
    DrawSeries(&canvas, s, color, l);
    if (!s.label.empty()) entries.push_back({&s, color});
  }
  const Legend legend = PlaceLegend(entries, series, o, l);
  for (const ReferenceLine& r : o.reference_lines) DrawReferenceLabel(&canvas, r, l, legend.box);
  canvas.ClearClip();

  // Frame, ticks and labels.
  canvas.StrokeRect(d, kAxisColor, 1.0);
  for (const internal::Tick& t : layout.x_ticks.major) {
    const double x = snap(l.ToPixelX(t.value));
    canvas.Line({x, d.bottom}, {x, d.bottom + kTickLength}, kAxisColor, 1.0);
    DrawTickLabel(&canvas, t, {x, d.bottom + kTickLength + 5.0}, 0.5, 0.0);
  }
  for (const internal::Tick& t : layout.y_ticks.major) {
    const double y = snap(l.ToPixelY(t.value));
    canvas.Line({d.left - kTickLength, y}, {d.left, y}, kAxisColor, 1.0);
    DrawTickLabel(&canvas, t, {d.left - kTickLength - 5.0, y}, 1.0, 0.5);
  }
  if (!o.x_label.empty()) {
    const TextSize t = Canvas::MeasureText(o.x_label, kLabelFont, kLabelStroke);
    canvas.Text(o.x_label, {0.5 * (d.left + d.right) - 0.5 * t.width, o.height - 10.0 - t.descent},
                kLabelFont, kTextColor, kLabelStroke);
  }
  if (!o.y_label.empty()) {
    const TextSize t = Canvas::MeasureText(o.y_label, kLabelFont, kLabelStroke);
    canvas.TextVertical(o.y_label, {12.0 + 0.5 * t.height(), 0.5 * (d.top + d.bottom)}, kLabelFont,
                        kTextColor, kLabelStroke);
  }
  if (!o.title.empty()) {
    const TextSize t = Canvas::MeasureText(o.title, kTitleFont, kTitleStroke);
    canvas.Text(o.title, {0.5 * (d.left + d.right) - 0.5 * t.width, 14.0 + t.ascent}, kTitleFont,
                kTextColor, kTitleStroke);
  }

  DrawLegend(&canvas, entries, legend);
  if (layout_out) {
    *layout_out = l;
    layout_out->legend_box = legend.box;
  }
  return canvas.ToImage();
}

std::string PlotContext(const PlotOptions& o) {
  return o.title.empty() ? std::string("plot") : "plot '" + o.title + "'";
}

}  // namespace

std::string AxisLabel(std::string_view quantity, std::string_view unit) {
  std::string s(quantity);
  if (!unit.empty()) s += " [" + std::string(unit) + "]";
  return s;
}

bool PlotOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (width < kMinWidth || height < kMinHeight)
    return fail("the size " + std::to_string(width) + " x " + std::to_string(height) +
                " px is below the minimum of " + std::to_string(kMinWidth) + " x " +
                std::to_string(kMinHeight));
  if (width > 16384 || height > 16384)
    return fail("the size " + std::to_string(width) + " x " + std::to_string(height) +
                " px exceeds 16384 px");
  // Every axis says what it shows and in which unit.
  auto blank = [](const std::string& s) { return s.find_first_not_of(" \t") == std::string::npos; };
  if (blank(x_label) || blank(y_label))
    return fail(std::string("the ") + (blank(x_label) ? "x" : "y") +
                " axis has no label: give its quantity and unit, e.g. AxisLabel(\"time\", \"s\")");
  auto check_range = [&](const std::optional<AxisRange>& r, bool log, const char* name) {
    if (!r) return true;
    if (!std::isfinite(r->min) || !std::isfinite(r->max) || !(r->min < r->max))
      return fail(std::string(name) + " [" + FormatValue(r->min) + ", " + FormatValue(r->max) +
                  "] is not a finite interval with min < max");
    if (log && r->min <= 0.0)
      return fail(std::string(name) + " starts at " + FormatValue(r->min) +
                  ", not positive, on a logarithmic axis");
    return true;
  };
  if (!check_range(x_range, log_x, "x_range") || !check_range(y_range, log_y, "y_range"))
    return false;
  for (std::size_t k = 0; k < reference_lines.size(); ++k) {
    const double y = reference_lines[k].y;
    if (!std::isfinite(y) || (log_y && y <= 0.0))
      return fail(
          "reference_lines[" + std::to_string(k) + "] at y = " + FormatValue(y) +
          (log_y ? " is not positive and finite on a logarithmic y axis" : " is not finite"));
  }
  return true;
}

double PlotLayout::ToPixelX(double x) const {
  const double a = Axis(log_x, x_range.min), b = Axis(log_x, x_range.max);
  return data_box.left + (Axis(log_x, x) - a) / (b - a) * data_box.width();
}

double PlotLayout::ToPixelY(double y) const {
  const double a = Axis(log_y, y_range.min), b = Axis(log_y, y_range.max);
  return data_box.bottom - (Axis(log_y, y) - a) / (b - a) * data_box.height();
}

Image RenderPlot(const std::vector<PlotSeries>& series, const PlotOptions& options,
                 PlotLayout* layout) {
  return RenderPlotImpl(series, options, PlotContext(options), layout);
}

void WritePlot(const std::string& path_png, const std::vector<PlotSeries>& series,
               const PlotOptions& options) {
  WritePng(path_png, RenderPlotImpl(series, options, path_png, nullptr));
}

namespace {

Image RenderGridImpl(const std::vector<PlotPanel>& panels, int columns, const std::string& title,
                     const std::string& context) {
  if (panels.empty()) throw Error(context + ": no panels to plot");
  if (columns < 1) throw Error(context + ": columns must be >= 1, not " + std::to_string(columns));
  std::vector<Image> images;
  images.reserve(panels.size());
  for (std::size_t k = 0; k < panels.size(); ++k)
    images.push_back(RenderPlotImpl(panels[k].series, panels[k].options,
                                    context + ", panel " + std::to_string(k), nullptr));
  Image grid = TileImages(images, columns);
  if (title.empty()) return grid;

  const TextSize t = Canvas::MeasureText(title, kTitleFont * 1.1, kTitleStroke);
  const int band = static_cast<int>(std::ceil(t.height() + 24.0));
  const int width = std::max(grid.width, static_cast<int>(std::ceil(t.width + 24.0)));
  Canvas canvas(width, band, kColorWhite, kSupersample);
  canvas.Text(title, {0.5 * (width - t.width), 14.0 + t.ascent}, kTitleFont * 1.1, kTextColor,
              kTitleStroke);
  const Image head = canvas.ToImage();
  Image out(width, band + grid.height, kColorWhite);
  for (int y = 0; y < band; ++y)
    std::memcpy(&out.rgb[3 * static_cast<std::size_t>(y) * width],
                &head.rgb[3 * static_cast<std::size_t>(y) * width],
                3 * static_cast<std::size_t>(width));
  const int x0 = (width - grid.width) / 2;
  for (int y = 0; y < grid.height; ++y)
    std::memcpy(&out.rgb[3 * (static_cast<std::size_t>(band + y) * width + x0)],
                &grid.rgb[3 * static_cast<std::size_t>(y) * grid.width],
                3 * static_cast<std::size_t>(grid.width));
  return out;
}

}  // namespace

Image RenderPlotGrid(const std::vector<PlotPanel>& panels, int columns, const std::string& title) {
  return RenderGridImpl(panels, columns, title, "plot grid");
}

void WritePlotGrid(const std::string& path_png, const std::vector<PlotPanel>& panels, int columns,
                   const std::string& title) {
  WritePng(path_png, RenderGridImpl(panels, columns, title, path_png));
}

}  // namespace motid
