#include "motid/viz/column_plots.h"

#include <algorithm>

#include "motid/core/error.h"

namespace motid {

void WriteColumnPlots(const std::string& path_png, const VectorX& time,
                      const std::vector<ColumnCurves>& curves, const ColumnPlotOptions& options) {
  const Eigen::Index n = time.size();
  const std::size_t num_panels = options.panel_titles.size();
  for (const ColumnCurves& c : curves)
    if (c.values.rows() != n || c.values.cols() != static_cast<Eigen::Index>(num_panels))
      throw Error(path_png + ": curves '" + c.label + "' are not samples x panels");
  if (options.y_labels.size() != 1 && options.y_labels.size() != num_panels)
    throw Error(path_png + ": give one y label, or one per panel");
  const Eigen::Index step =
      options.max_points > 0 ? std::max<Eigen::Index>(1, n / options.max_points) : 1;
  std::vector<PlotPanel> panels;
  for (std::size_t j = 0; j < num_panels; ++j) {
    PlotPanel panel;
    for (const ColumnCurves& c : curves) {
      PlotSeries s;
      s.label = c.label;
      s.style = c.style;
      s.line_width = c.line_width;
      for (Eigen::Index k = 0; k < n; k += step) {
        s.x.push_back(time[k]);
        s.y.push_back(c.values(k, static_cast<Eigen::Index>(j)));
      }
      panel.series.push_back(std::move(s));
    }
    panel.options.title = options.panel_titles[j];
    // units: the caller's x_label, "quantity [unit]" (default "time [s]")
    panel.options.x_label = options.x_label;
    // units: the caller's y_labels, "quantity [unit]" (e.g. JointQuantityLabel())
    panel.options.y_label = options.y_labels[options.y_labels.size() == 1 ? 0 : j];
    panel.options.width = options.width;
    panel.options.height = options.height;
    panel.options.legend = options.legend;
    if (j < options.reference_lines.size())
      panel.options.reference_lines = options.reference_lines[j];
    panels.push_back(std::move(panel));
  }
  WritePlotGrid(path_png, panels, options.columns, options.title);
}

}  // namespace motid
