// Line plots of time series and convergence histories, written as PNG.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "motid/viz/color.h"
#include "motid/viz/image.h"

namespace motid {

enum class LineStyle {
  kSolid,    ///< a continuous line through the points
  kDashed,   ///< a dashed line through the points
  kMarkers,  ///< a filled dot at every point, no line
};

/// One curve: y over x. A point with a non-finite x or y is a gap: the line breaks there.
struct PlotSeries {
  std::string label;  ///< legend entry; empty: not listed in the legend
  std::vector<double> x;
  std::vector<double> y;       ///< as many values as x
  std::optional<Color> color;  ///< default: SeriesColor(index of the series)
  LineStyle style = LineStyle::kSolid;
  double line_width = 2.0;     ///< [px]
  double marker_radius = 3.0;  ///< [px], for LineStyle::kMarkers
};

/// A closed interval of an axis in data units.
struct AxisRange {
  double min = 0.0;
  double max = 1.0;
};

/// A horizontal line across the plot at a fixed y, e.g. a torque limit.
struct ReferenceLine {
  double y = 0.0;     ///< in data units
  std::string label;  ///< drawn at the right end of the line; may be empty
  Color color{200, 40, 40};
  bool dashed = true;
};

enum class LegendPosition { kAuto, kTopRight, kTopLeft, kBottomRight, kBottomLeft, kNone };

/// An axis label: "quantity [unit]" ("time [s]", "joint torque [N m]"); a dimensionless
/// quantity has an empty unit ("condition number").
std::string AxisLabel(std::string_view quantity, std::string_view unit);

struct PlotOptions {
  std::string title;
  /// Axis labels, required (IsValid): quantity and unit, as AxisLabel() writes them.
  std::string x_label;
  std::string y_label;
  int width = 900;                   ///< image width [px], >= 200
  int height = 600;                  ///< image height [px], >= 150
  bool log_x = false;                ///< logarithmic x axis: every finite x must be > 0
  bool log_y = false;                ///< logarithmic y axis: every finite y must be > 0
  std::optional<AxisRange> x_range;  ///< fixed x range; default: the data's
  std::optional<AxisRange> y_range;  ///< fixed y range; default: the data's and reference lines'
  std::vector<ReferenceLine> reference_lines;
  /// kAuto picks the inner corner of the data area that hides the fewest data points and
  /// reference lines. Labels of reference lines move to the left end where the legend would hide
  /// them.
  LegendPosition legend = LegendPosition::kAuto;

  /// False, with the reason in `why` (if not null), for a missing axis label, sizes below the
  /// minimum, empty, reversed or non-finite ranges, non-positive ranges or reference lines on
  /// logarithmic axes.
  bool IsValid(std::string* why) const;
};

/// Where a plot put its data, in image coordinates [px] (see PixelBox).
struct PlotLayout {
  PixelBox data_box;    ///< the framed data area
  PixelBox legend_box;  ///< the legend frame; empty if there is no legend
  AxisRange x_range;    ///< the x values at data_box.left and data_box.right
  AxisRange y_range;    ///< the y values at data_box.bottom and data_box.top
  bool log_x = false;
  bool log_y = false;

  /// Image coordinates of a data point (not clamped to the data area).
  double ToPixelX(double x) const;
  double ToPixelY(double y) const;
};

/// Draws the series with axes, ticks and tick labels at round values (decades on logarithmic
/// axes), light grey grid lines, axis labels, title, reference lines and a legend, on white.
/// @param[out] layout  if not null, where the data landed.
/// Throws motid::Error for invalid options, x and y of different lengths, or non-positive values on
/// a logarithmic axis, naming the series and the index of the first bad value.
Image RenderPlot(const std::vector<PlotSeries>& series, const PlotOptions& options,
                 PlotLayout* layout = nullptr);

/// RenderPlot() written atomically as PNG to `path_png`; errors name the path.
void WritePlot(const std::string& path_png, const std::vector<PlotSeries>& series,
               const PlotOptions& options);

/// One subplot of a grid.
struct PlotPanel {
  std::vector<PlotSeries> series;
  PlotOptions options;  ///< each panel keeps its own size, ranges and legend
};

/// The panels in a grid of `columns` columns (>= 1), row by row (e.g. one panel per joint), under
/// an optional overall `title`. Cells are as large as the largest panel. Throws motid::Error for
/// no panels, columns < 1, or any error of RenderPlot(), naming the panel's index.
Image RenderPlotGrid(const std::vector<PlotPanel>& panels, int columns,
                     const std::string& title = {});

/// RenderPlotGrid() written atomically as PNG to `path_png`; errors name the path and the panel.
void WritePlotGrid(const std::string& path_png, const std::vector<PlotPanel>& panels, int columns,
                   const std::string& title = {});

}  // namespace motid
