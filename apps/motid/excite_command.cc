#include "excite_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "excite_config.h"
#include "motid/bspline/bspline_trajectory.h"
#include "motid/bspline/fourier_trajectory.h"
#include "motid/core/json_writer.h"
#include "motid/core/progress.h"
#include "motid/excite/design_excitation.h"
#include "motid/excite/excite_summary.h"
#include "motid/io/csv.h"
#include "motid/io/number_format.h"
#include "motid/io/trajectory_file.h"
#include "motid/model/coordinate_names.h"
#include "motid/viz/axis_labels.h"
#include "motid/viz/plot.h"
#include "version.h"

namespace motid::app {
namespace {

namespace fs = std::filesystem;
constexpr std::string_view kName = "excite";

// ---- outputs ----

std::string CoefficientsYaml(const ExciteRequest& req, const JointTrajectory& trajectory,
                             const VectorX& params) {
  std::ostringstream y;
  const std::vector<std::string> names = CoordinateNames(req.model);
  y << "# motid excite " << kVersion << ": the designed trajectory, from " << req.config_path
    << "\n";
  y << "joints: [";
  for (std::size_t j = 0; j < names.size(); ++j) y << (j ? ", " : "") << names[j];
  y << "]\nduration: " << FormatShortest(req.options.trajectory.duration) << "\n";
  MatrixX c;
  if (const auto* f = dynamic_cast<const FourierTrajectory*>(&trajectory)) {
    y << "kind: fourier\n";
    y << "# q_j(t) = q0_j + sum_l a_jl / (w l) sin(w l t) - b_jl / (w l) cos(w l t)\n";
    y << "harmonics: " << f->num_harmonics() << "\n";
    y << "base_frequency_rad_s: " << FormatShortest(f->base_frequency()) << "\n";
    y << "# one row per joint: [q0, a_1 .. a_L, b_1 .. b_L]\n";
    c = f->Coefficients(params);
  } else if (const auto* b = dynamic_cast<const BSplineTrajectory*>(&trajectory)) {
    y << "kind: bspline\ndegree: " << b->degree() << "\nspacing: " << FormatShortest(b->spacing())
      << "\n# one row per joint: all control points c_0 .. c_n-1 (uniform knots, clamped ends)\n";
    c = b->Coefficients(params);
  }
  y << "coefficients:\n";
  for (Eigen::Index j = 0; j < c.rows(); ++j) {
    y << "  - [";
    for (Eigen::Index k = 0; k < c.cols(); ++k) y << (k ? ", " : "") << FormatShortest(c(j, k));
    y << "]\n";
  }
  y << "parameters: [";
  for (Eigen::Index k = 0; k < params.size(); ++k)
    y << (k ? ", " : "") << FormatShortest(params[k]);
  y << "]\n";
  return y.str();
}

void WriteSamples(const fs::path& path, const std::vector<std::string>& names, const VectorX& t,
                  const std::vector<std::pair<std::string, const MatrixX*>>& blocks) {
  TimeTable table;
  table.time = t;
  int cols = 0;
  for (const auto& b : blocks) cols += static_cast<int>(b.second->cols());
  table.values.resize(t.size(), cols);
  int c = 0;
  for (const auto& b : blocks)
    for (Eigen::Index j = 0; j < b.second->cols(); ++j, ++c) {
      table.labels.push_back(b.first + ":" + names[static_cast<std::size_t>(j)]);
      table.values.col(c) = b.second->col(j);
    }
  WriteCsv(path, table);
}

void WritePlots(const fs::path& dir, const ExciteRequest& req, const VectorX& times,
                const std::vector<const MatrixX*>& designed,
                const std::vector<const MatrixX*>& base) {
  const std::vector<std::string> names = CoordinateNames(req.model);
  const std::vector<double> x(times.data(), times.data() + times.size());
  const char* file[] = {"positions.png", "velocities.png", "torques.png"};
  const JointQuantity what[] = {JointQuantity::kPosition, JointQuantity::kVelocity,
                                JointQuantity::kTorque};
  const char* title[] = {"joint positions", "joint velocities", "joint torques"};
  for (int kind = 0; kind < 3; ++kind) {
    std::vector<PlotPanel> panels;
    for (std::size_t j = 0; j < names.size(); ++j) {
      PlotPanel panel;
      panel.options.title = names[j];
      panel.options.x_label = "time [s]";
      panel.options.y_label = JointQuantityLabel(req.model, static_cast<int>(j), what[kind]);
      panel.options.width = 640;
      panel.options.height = 380;
      for (int s = 0; s < 2; ++s) {
        PlotSeries series;
        series.label = s == 0 ? "designed" : "random baseline";
        series.style = s == 0 ? LineStyle::kSolid : LineStyle::kDashed;
        series.line_width = s == 0 ? 2.0 : 1.5;
        series.x = x;
        const MatrixX& m = *(s == 0 ? designed : base)[static_cast<std::size_t>(kind)];
        for (Eigen::Index k = 0; k < m.rows(); ++k)
          series.y.push_back(m(k, static_cast<Eigen::Index>(j)));
        panel.series.push_back(std::move(series));
      }
      const Eigen::Index jj = static_cast<Eigen::Index>(j);
      const double lo = kind == 0   ? req.options.q_lower[jj]
                        : kind == 1 ? -req.options.qd_max[jj]
                                    : -req.options.tau_max[jj];
      const double hi = kind == 0   ? req.options.q_upper[jj]
                        : kind == 1 ? req.options.qd_max[jj]
                                    : req.options.tau_max[jj];
      if (std::isfinite(lo)) panel.options.reference_lines.push_back({lo, "limit"});
      if (std::isfinite(hi)) panel.options.reference_lines.push_back({hi, "limit"});
      panels.push_back(std::move(panel));
    }
    WritePlotGrid((dir / file[kind]).string(), panels, 2, title[kind]);
  }
}

int RunExcite(const ExciteRequest& req) {
  const Model& model = req.model;
  DesignExcitationOptions options = req.options;
  ProgressReporter reporter(&std::cerr, StderrProgressOptions(std::string("motid ").append(kName)));
  options.design.candidate_progress = [&reporter](int done, int total) {
    reporter.Update(done, total, "random feasible candidates");
  };
  options.design.progress = [&reporter, max = options.design.max_iterations](
                                int start, int stage, int iteration, double cost) {
    reporter.Update(iteration, max, "iterations",
                    "start " + std::to_string(start) + " stage " + std::to_string(stage) +
                        ", cost " + FormatDigits(cost, 5));
    return true;
  };
  options.progress = [&reporter](const std::string& line) { reporter.Message(line); };
  const DesignExcitationResult r = DesignExcitation(model, options);
  reporter.Finish();
  const ExcitationDesign& design = r.design;

  std::ostringstream out;
  JsonWriter json(&out);
  json.BeginObject();
  json.Member("command", kName);
  json.Member("version", kVersion);
  json.Member("config", req.config_path);
  WriteExciteSummary(model, options, r, &json);
  json.EndObject();
  out << "\n";
  std::cout << out.str();

  if (!req.out_dir.empty()) {
    const fs::path dir = req.out_dir;
    const std::vector<std::string> names = CoordinateNames(model);
    WriteFileAtomically(dir / "report.json", out.str());
    WriteFileAtomically(dir / "coefficients.yaml",
                        CoefficientsYaml(req, *r.trajectory, design.params));
    WriteFileAtomically(dir / "baseline_coefficients.yaml",
                        CoefficientsYaml(req, *r.trajectory, design.baseline_params));
    SampledTrajectory trajectory;
    trajectory.names = names;
    trajectory.time = r.output_times;
    trajectory.q = r.q;
    trajectory.qd = r.qd;
    trajectory.qdd = r.qdd;
    WriteTrajectory(dir / "trajectory.csv", trajectory);
    // The model's torques along the trajectory, in the layout `motid identify` reads.
    WriteSamples(dir / "model_torques.csv", names, r.output_times,
                 {{"q", &r.q}, {"qd", &r.qd}, {"tau", &r.tau}});
    WritePlots(dir, req, r.output_times, {&r.q, &r.qd, &r.tau},
               {&r.baseline_q, &r.baseline_qd, &r.baseline_tau});
    Progress(kName, "wrote " + dir.string());
  }
  return kExitSuccess;
}

}  // namespace

SubcommandAction AddExciteCommand(CLI::App* command) {
  auto args = std::make_shared<ExciteArgs>();
  AddCommonOptions(command, &args->common);
  command
      ->add_option("--max-iterations", args->max_iterations,
                   "override solver.max_iterations (per penalty stage)")
      ->type_name("N");
  command->add_option("--starts", args->starts, "override solver.starts")->type_name("N");
  command->add_option("--seed", args->seed, "override solver.seed")->type_name("N");
  command->add_option("--threads", args->threads, "override solver.threads (0: all)")
      ->type_name("N");
  command->footer(
      "The config sets model, parameters, trajectory, limits, criterion, solver and output; see "
      "docs/excitation.md and data/examples/excite_tx40.yaml.");
  return [args] { return RunExcite(ReadExciteRequest(*args)); };
}

}  // namespace motid::app
