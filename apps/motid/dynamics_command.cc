#include "dynamics_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "dynamics_config.h"
#include "motid/core/atomic_file.h"
#include "motid/core/json_writer.h"
#include "motid/core/progress.h"
#include "motid/dynamics/dynamics_report.h"
#include "motid/dynamics/dynamics_summary.h"
#include "motid/dynamics/residual_reduction_report.h"
#include "motid/viz/column_plots.h"
#include "motid/viz/plot.h"

namespace motid::app {
namespace {

namespace fs = std::filesystem;
constexpr std::string_view kName = "dynamics";

struct DynamicsArgs {
  CommonOptions common;
  double lowpass_hz = 0.0;
  bool lowpass_given = false;
  std::string time;  // "T0,T1"
};

std::vector<double> Column(const Eigen::Ref<const MatrixX>& m, int c) {
  return std::vector<double>(m.col(c).data(), m.col(c).data() + m.rows());
}

PlotSeries Series(std::string label, const std::vector<double>& x, std::vector<double> y) {
  PlotSeries s;
  s.label = std::move(label);
  s.x = x;
  s.y = std::move(y);
  return s;
}

PlotOptions Options(std::string title, std::string y_label) {
  PlotOptions o;
  o.title = std::move(title);
  o.x_label = "time [s]";
  o.y_label = std::move(y_label);  // units: the callers pass "moment [N m]", "force [N]"
  return o;
}

// The corrected coordinates, the residuals after the correction and their plot before/after.
void WriteReductionOutputs(const fs::path& out, const TrialDynamicsResult& r,
                           const ResidualReductionResult& red) {
  WriteResidualReductionTables(out, r, red);
  const std::vector<double> t(r.time.data(), r.time.data() + r.time.size());
  std::vector<PlotPanel> panels(6);
  const char* axes[3] = {"x", "y", "z"};
  for (int k = 0; k < 6; ++k) {
    const bool f = k < 3;
    const Eigen::MatrixX3d& before = f ? red.force_before : red.moment_before;
    const Eigen::MatrixX3d& after = f ? red.force_after : red.moment_after;
    panels[k].series.push_back(Series("before", t, Column(before, k % 3)));
    panels[k].series.push_back(Series("after", t, Column(after, k % 3)));
    panels[k].options =
        Options(std::string(f ? "F" : "M").append(axes[k % 3]), f ? "force [N]" : "moment [N m]");
    panels[k].options.width = 420;
    panels[k].options.height = 280;
  }
  WritePlotGrid((out / "residuals_reduced.png").string(), panels, 3,
                "Root residuals before and after reduction (world axes)");
}

void WriteOutputs(const fs::path& out, const DynamicsConfig& config, const DynamicsReport& report,
                  double wall_time) {
  const TrialDynamicsResult& r = report.result;
  WriteDynamicsTables(out, r);

  // Moments (and forces) per coordinate, one panel each.
  ColumnCurves moments;
  moments.values = r.generalized_forces;
  ColumnPlotOptions o;
  o.title = "Generalized forces per coordinate";
  o.panel_titles = r.coordinate_names;
  for (std::size_t c = 0; c < r.coordinate_names.size(); ++c)
    o.y_labels.push_back(r.rotational[c] ? "moment [N m]" : "force [N]");
  o.width = 420;
  o.height = 280;
  o.columns = config.plot_columns;
  o.legend = LegendPosition::kNone;
  WriteColumnPlots((out / "moments.png").string(), r.time, {moments}, o);
  const std::vector<double> t(r.time.data(), r.time.data() + r.time.size());
  std::vector<PlotPanel> residual_panels(2);
  const char* axes[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    residual_panels[0].series.push_back(
        Series(std::string("F").append(axes[k]), t, Column(r.residual_force, k)));
    residual_panels[1].series.push_back(
        Series(std::string("M").append(axes[k]), t, Column(r.residual_moment, k)));
  }
  residual_panels[0].options = Options("Residual force at the root", "force [N]");
  residual_panels[1].options = Options("Residual moment at the root", "moment [N m]");
  WritePlotGrid((out / "residuals.png").string(), residual_panels, 2,
                "Root residuals (world axes)");
  if (report.reduction) WriteReductionOutputs(out, r, *report.reduction);

  std::ostringstream s;
  JsonWriter j(&s);
  j.BeginObject();
  j.Member("source", config.source);
  WriteDynamicsSummary(config.request, report, wall_time, &j);
  j.EndObject();
  s << '\n';
  WriteFileAtomically(out / "summary.json", s.str());
}

int Run(const DynamicsArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  if (args.common.config_path.empty())
    throw Error("a config is required: motid dynamics CONFIG.yaml|SETUP.xml [--out DIR]");
  DynamicsConfig config = ReadDynamicsFile(args.common.config_path);
  if (args.lowpass_given) {
    if (!std::isfinite(args.lowpass_hz)) throw Error("--lowpass-hz must be a finite number");
    config.request.trial.cutoff_hz = args.lowpass_hz;
  }
  if (!args.time.empty()) {
    const VectorX t = ParseNumberList(args.time, "--time");
    CheckSize(t, 2, "--time", "start and end [s]");
    if (!(t[0] <= t[1])) throw Error("--time: the start must not be after the end");
    config.request.trial.start_time = t[0];
    config.request.trial.end_time = t[1];
  }
  std::string why;
  if (!config.request.IsValid(&why)) throw Error(args.common.config_path + ": " + why);
  if (!args.common.out_dir.empty()) PrepareOutputDirectory(args.common.out_dir, "--out");

  Progress(kName, "model " + config.request.model.string());
  ProgressReporter reporter(&std::cerr, StderrProgressOptions(std::string("motid ").append(kName)));
  config.request.trial.progress = [&reporter](int done, int total) {
    reporter.Update(done, total, "frames");
  };
  const DynamicsReport report = RunDynamics(config.request);
  reporter.Finish();
  for (const std::string& note : report.notes) Progress(kName, note);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream line;
  line.precision(4);
  line << report.result.time.size() << " frames; residual force RMS [N] "
       << report.residual_force_rms.transpose() << ", moment RMS [N m] "
       << report.residual_moment_rms.transpose();
  Progress(kName, line.str());
  if (report.reduction) {
    std::ostringstream reduced;
    reduced.precision(4);
    reduced << "after reduction: residual force RMS [N] "
            << AxisRms(report.reduction->force_after).transpose() << ", moment RMS [N m] "
            << AxisRms(report.reduction->moment_after).transpose() << "; largest RMS angle change "
            << MaxAngleChangeDeg(*report.reduction, report.result.rotational) << " deg";
    Progress(kName, reduced.str());
  }
  if (args.common.out_dir.empty()) return kExitSuccess;
  WriteOutputs(args.common.out_dir, config, report, wall);
  Progress(kName, "wrote " + args.common.out_dir +
                      ": inverse_dynamics.sto joint_powers.sto residuals.sto moments.png "
                      "residuals.png summary.json");
  return kExitSuccess;
}

}  // namespace

SubcommandAction AddDynamicsCommand(CLI::App* command) {
  auto args = std::make_shared<DynamicsArgs>();
  AddCommonOptions(command, &args->common);
  command->add_option_function<double>(
      "--lowpass-hz",
      [args](double v) {
        args->lowpass_hz = v;
        args->lowpass_given = true;
      },
      "low-pass cut-off of the coordinates [Hz]; negative: none");
  command->add_option("--time", args->time, "time range T0,T1 [s]");
  return [args] { return Run(*args); };
}

}  // namespace motid::app
