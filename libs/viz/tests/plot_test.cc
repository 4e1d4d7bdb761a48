// Plots: read back the PNG and find the curves, legend and reference lines where they belong.
#include "motid/viz/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "motid/core/error.h"
#include "test_util.h"

namespace motid {
namespace {

// Options with both axes labelled, as every plot needs.
PlotOptions Labelled() {
  PlotOptions o;
  o.x_label = AxisLabel("time", "s");
  o.y_label = AxisLabel("angle", "rad");
  return o;
}

using testing::CountPixels;
using testing::Near;
using testing::ReadBack;
using testing::ScratchFolder;

constexpr Color kBlue{20, 60, 220};
constexpr Color kRed{220, 30, 30};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

PlotSeries Constant(double y, Color color, const std::string& label = "zero") {
  PlotSeries s;
  s.label = label;
  s.color = color;
  for (int k = 0; k <= 100; ++k) {
    s.x.push_back(0.1 * k);
    s.y.push_back(y);
  }
  return s;
}

// Rows of column x where the pixel has the colour (as drawn at full coverage).
std::vector<int> RowsWithColour(const Image& image, int x, Color c) {
  std::vector<int> rows;
  for (int y = 0; y < image.height; ++y)
    if (Near(image.pixel(x, y), c, 60)) rows.push_back(y);
  return rows;
}

TEST(Plot, WritesAPngOfTheRequestedSize) {
  const auto path = ScratchFolder() / "plot.png";
  PlotOptions o = Labelled();
  o.title = "Joint torques";
  o.x_label = "time [s]";
  o.y_label = "torque [Nm]";
  o.width = 640;
  o.height = 480;
  WritePlot(path.string(), {Constant(1.0, kBlue)}, o);
  const Image image = ReadBack(path);
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 480);
  EXPECT_TRUE(Near(image.pixel(2, 2), kColorWhite, 0));  // white background
}

TEST(Plot, HorizontalLineAtZeroLandsOnTheExpectedRow) {
  PlotOptions o = Labelled();
  o.y_range = AxisRange{-1.0, 1.0};
  o.legend = LegendPosition::kNone;
  PlotLayout layout;
  const std::vector<PlotSeries> series = {Constant(0.0, kBlue)};
  const Image rendered = RenderPlot(series, o, &layout);
  const auto path = ScratchFolder() / "zero.png";
  WritePlot(path.string(), series, o);
  const Image image = ReadBack(path);
  ASSERT_EQ(image.width, 900);
  ASSERT_EQ(image.height, 600);
  EXPECT_EQ(image.rgb, rendered.rgb);

  const int expected_row = static_cast<int>(std::floor(layout.ToPixelY(0.0)));
  EXPECT_NEAR(expected_row, 0.5 * (layout.data_box.top + layout.data_box.bottom), 1.0);
  for (const double x : {1.0, 5.0, 9.0}) {
    const int column = static_cast<int>(std::floor(layout.ToPixelX(x)));
    const std::vector<int> rows = RowsWithColour(image, column, kBlue);
    ASSERT_FALSE(rows.empty()) << "x = " << x;
    for (const int row : rows) EXPECT_NEAR(row, expected_row, 2) << "x = " << x;
  }
}

TEST(Plot, LegendIsDrawnAndHoldsTheSeriesColour) {
  PlotOptions o = Labelled();
  o.y_range = AxisRange{-1.0, 1.0};
  PlotLayout layout;
  const Image image = RenderPlot({Constant(-0.8, kBlue, "measured torque")}, o, &layout);
  const PixelBox& b = layout.legend_box;
  ASSERT_FALSE(b.empty());
  // The curve runs along the bottom, so the legend goes to the top.
  EXPECT_LT(b.bottom, 0.5 * (layout.data_box.top + layout.data_box.bottom));
  const int x0 = static_cast<int>(b.left) + 2, x1 = static_cast<int>(b.right) - 1;
  const int y0 = static_cast<int>(b.top) + 2, y1 = static_cast<int>(b.bottom) - 1;
  const int area = (x1 - x0) * (y1 - y0);
  const int white = CountPixels(image, x0, y0, x1, y1, kColorWhite, 10);
  EXPECT_GT(area - white, 100);                                  // text and sample line
  EXPECT_GT(CountPixels(image, x0, y0, x1, y1, kBlue, 40), 20);  // the sample line
}

TEST(Plot, NanValuesBreakTheLine) {
  PlotSeries s = Constant(0.5, kBlue);
  for (std::size_t k = 0; k < s.x.size(); ++k)
    if (s.x[k] > 4.5 && s.x[k] < 5.5) s.y[k] = kNaN;
  PlotOptions o = Labelled();
  o.y_range = AxisRange{0.0, 1.0};
  PlotLayout layout;
  const Image image = RenderPlot({s}, o, &layout);
  auto column = [&](double x) { return static_cast<int>(std::floor(layout.ToPixelX(x))); };
  EXPECT_FALSE(RowsWithColour(image, column(2.0), kBlue).empty());
  EXPECT_FALSE(RowsWithColour(image, column(8.0), kBlue).empty());
  EXPECT_TRUE(RowsWithColour(image, column(5.0), kBlue).empty());
}

TEST(Plot, ReferenceLinesAreDrawnAtTheirValue) {
  PlotOptions o = Labelled();
  o.y_range = AxisRange{-2.0, 2.0};
  o.reference_lines = {{1.5, "limit", kRed, false}, {-1.5, "", kRed, true}};
  PlotLayout layout;
  const Image image = RenderPlot({Constant(0.0, kBlue)}, o, &layout);
  const int column = static_cast<int>(std::floor(layout.ToPixelX(3.0)));
  const int row = static_cast<int>(std::floor(layout.ToPixelY(1.5)));
  EXPECT_GT(CountPixels(image, column - 1, row - 2, column + 2, row + 3, kRed, 60), 0);
}

TEST(Plot, DataFarOutsideAFixedRangeIsClippedToTheFrame) {
  PlotSeries s;
  s.x = {0.0, 1.0, 2.0, 3.0};
  s.y = {0.0, 1e12, -1e12, 0.0};
  s.color = kBlue;
  PlotOptions o = Labelled();
  o.y_range = AxisRange{-1.0, 1.0};
  o.legend = LegendPosition::kNone;
  PlotLayout layout;
  const Image image = RenderPlot({s}, o, &layout);
  const PixelBox& d = layout.data_box;
  EXPECT_GT(CountPixels(image, static_cast<int>(d.left), static_cast<int>(d.top),
                        static_cast<int>(d.right), static_cast<int>(d.bottom), kBlue, 60),
            100);
  EXPECT_EQ(CountPixels(image, 0, 0, image.width, static_cast<int>(d.top) - 1, kBlue, 60), 0);
  EXPECT_EQ(
      CountPixels(image, 0, static_cast<int>(d.bottom) + 2, image.width, image.height, kBlue, 60),
      0);
}

TEST(Plot, AutomaticRangeContainsDataAndReferenceLines) {
  PlotOptions o = Labelled();
  o.reference_lines = {{5.0, "upper", kRed, true}};
  PlotLayout layout;
  PlotSeries s = Constant(0.0, kBlue);
  s.y[10] = -2.0;
  RenderPlot({s}, o, &layout);
  EXPECT_LT(layout.y_range.min, -2.0);
  EXPECT_GT(layout.y_range.max, 5.0);
  EXPECT_DOUBLE_EQ(layout.x_range.min, 0.0);
  EXPECT_DOUBLE_EQ(layout.x_range.max, 10.0);
}

TEST(Plot, LogAxesAcceptPositiveData) {
  PlotSeries s;
  s.label = "cost";
  for (int k = 1; k <= 50; ++k) {
    s.x.push_back(k);
    s.y.push_back(std::pow(10.0, -0.2 * k));
  }
  s.y[7] = kNaN;  // a gap is fine
  PlotOptions o = Labelled();
  o.log_x = true;
  o.log_y = true;
  PlotLayout layout;
  const Image image = RenderPlot({s}, o, &layout);
  EXPECT_EQ(image.width, 900);
  EXPECT_GT(layout.y_range.min, 0.0);
  EXPECT_LT(layout.y_range.min, 1e-10);
  EXPECT_GT(layout.y_range.max, 0.6);
  // Decade 10^-5 sits where the log scale puts it.
  const double t = (std::log10(1e-5) - std::log10(layout.y_range.min)) /
                   (std::log10(layout.y_range.max) - std::log10(layout.y_range.min));
  EXPECT_NEAR(layout.ToPixelY(1e-5), layout.data_box.bottom - t * layout.data_box.height(), 1e-9);
}

TEST(Plot, LogAxesRejectNonPositiveValuesNamingTheSeries) {
  PlotSeries s;
  s.label = "residual";
  s.x = {1, 2, 3, 4};
  s.y = {1.0, 0.1, 0.01, 0.0};
  PlotOptions o = Labelled();
  o.log_y = true;
  try {
    RenderPlot({s}, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'residual'"), std::string::npos) << what;
    EXPECT_NE(what.find("y[3]"), std::string::npos) << what;
  }
  s.y[3] = 1e-3;
  s.x[0] = -1.0;
  o.log_x = true;
  EXPECT_THROW(RenderPlot({s}, o), Error);
  o.log_x = false;
  EXPECT_NO_THROW(RenderPlot({s}, o));
  o.y_range = AxisRange{0.0, 1.0};
  EXPECT_THROW(RenderPlot({s}, o), Error);
  o.y_range.reset();
  o.reference_lines = {{-1.0, "lower", kRed, true}};
  EXPECT_THROW(RenderPlot({s}, o), Error);
}

TEST(Plot, InvalidInputThrowsNamingThePath) {
  const auto path = (ScratchFolder() / "bad.png").string();
  PlotSeries s;
  s.x = {0, 1, 2};
  s.y = {0, 1};
  try {
    WritePlot(path, {s}, Labelled());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3 x values but 2 y values"), std::string::npos);
  }
  PlotOptions small = Labelled();
  small.width = 50;
  EXPECT_THROW(RenderPlot({}, small), Error);
  PlotOptions reversed = Labelled();
  reversed.y_range = AxisRange{1.0, -1.0};
  EXPECT_THROW(RenderPlot({}, reversed), Error);
  EXPECT_THROW(WritePlot((ScratchFolder() / "missing" / "a.png").string(), {}, Labelled()), Error);
}

TEST(Plot, EveryAxisNeedsItsQuantityAndUnit) {
  EXPECT_EQ(AxisLabel("joint torque", "N m"), "joint torque [N m]");
  EXPECT_EQ(AxisLabel("condition number", ""), "condition number");
  const PlotSeries s = Constant(1.0, SeriesColor(0), "a");
  std::string why;
  EXPECT_FALSE(PlotOptions{}.IsValid(&why));
  EXPECT_NE(why.find("x axis has no label"), std::string::npos) << why;
  PlotOptions o = Labelled();
  o.y_label = "  ";
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("y axis has no label"), std::string::npos) << why;
  EXPECT_THROW(RenderPlot({s}, o), Error);
  std::vector<PlotPanel> panels(1);
  panels[0].series = {s};
  EXPECT_THROW(RenderPlotGrid(panels, 1), Error);
}

TEST(Plot, EmptyAndAllNanPlotsStillDrawAxes) {
  PlotSeries s;
  s.x = {kNaN, kNaN};
  s.y = {1.0, kNaN};
  PlotLayout layout;
  const Image image = RenderPlot({s}, Labelled(), &layout);
  EXPECT_EQ(image.width, 900);
  EXPECT_DOUBLE_EQ(layout.x_range.min, 0.0);
  EXPECT_DOUBLE_EQ(layout.x_range.max, 1.0);
}

TEST(Plot, GridPlacesOnePanelPerCellUnderTheTitle) {
  std::vector<PlotPanel> panels(5);
  for (int j = 0; j < 5; ++j) {
    panels[j].series = {Constant(0.1 * j, SeriesColor(j), "joint " + std::to_string(j + 1))};
    panels[j].options = Labelled();
    panels[j].options.title = "joint " + std::to_string(j + 1);
    panels[j].options.width = 400;
    panels[j].options.height = 300;
  }
  const Image without = RenderPlotGrid(panels, 2);
  EXPECT_EQ(without.width, 800);
  EXPECT_EQ(without.height, 900);
  const auto path = ScratchFolder() / "grid.png";
  WritePlotGrid(path.string(), panels, 2, "Joint angles");
  const Image with = ReadBack(path);
  EXPECT_EQ(with.width, 800);
  EXPECT_GT(with.height, 900);
  EXPECT_THROW(RenderPlotGrid(panels, 0), Error);
  EXPECT_THROW(RenderPlotGrid({}, 2), Error);
  panels[3].options.log_y = true;
  panels[3].series[0].y[0] = -1.0;
  try {
    RenderPlotGrid(panels, 2);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("panel 3"), std::string::npos) << e.what();
  }
}

TEST(Plot, SeriesColoursAreDistinct) {
  for (int i = 0; i < 10; ++i)
    for (int j = i + 1; j < 30; ++j)
      EXPECT_FALSE(SeriesColor(i) == SeriesColor(j)) << i << " " << j;
}

}  // namespace
}  // namespace motid
