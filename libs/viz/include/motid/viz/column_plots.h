// A grid of one plot panel per column of sampled signals (one per joint, say), each panel holding
// that column of every curve set over time: measured against predicted torques, a designed
// trajectory against its baseline, the moments of each coordinate.
#pragma once

#include <string>
#include <vector>

#include "motid/spatial/types.h"
#include "motid/viz/plot.h"

namespace motid {

/// Curves of one kind: column j of `values` is drawn in panel j.
struct ColumnCurves {
  std::string label;  ///< legend entry; empty: not listed
  MatrixX values;     ///< samples x panels
  LineStyle style = LineStyle::kSolid;
  double line_width = 2.0;  ///< [px]
};

/// Choices for WriteColumnPlots().
struct ColumnPlotOptions {
  std::string title;                      ///< over the grid; may be empty
  std::vector<std::string> panel_titles;  ///< one per panel
  std::vector<std::string> y_labels;      ///< one per panel, or one for all
  std::string x_label = "time [s]";
  int width = 640, height = 380;  ///< of each panel [px]
  int columns = 2;                ///< of the grid
  LegendPosition legend = LegendPosition::kAuto;
  std::vector<std::vector<ReferenceLine>> reference_lines;  ///< per panel, or empty
  /// > 0: draw every (samples / max_points)-th sample only, to keep long curves readable.
  int max_points = 0;
};

/// Writes the grid as PNG to `path_png` (atomically). Throws motid::Error when the curves'
/// sizes do not match `time` and the panel titles, or for what WritePlotGrid() rejects.
void WriteColumnPlots(const std::string& path_png, const VectorX& time,
                      const std::vector<ColumnCurves>& curves, const ColumnPlotOptions& options);

}  // namespace motid
