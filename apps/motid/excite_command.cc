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
#include "motid/core/json_writer.h"
#include "motid/core/progress.h"
#include "motid/excite/design_excitation.h"
#include "motid/excite/excitation_report.h"
#include "motid/excite/excite_summary.h"
#include "motid/io/csv.h"
#include "motid/io/number_format.h"
#include "motid/io/trajectory_file.h"
#include "motid/model/coordinate_names.h"
#include "motid/viz/axis_labels.h"
#include "motid/viz/column_plots.h"
#include "version.h"

namespace motid::app {
namespace {

namespace fs = std::filesystem;
constexpr std::string_view kName = "excite";

// ---- outputs ----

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
  const char* file[] = {"positions.png", "velocities.png", "torques.png"};
  const JointQuantity what[] = {JointQuantity::kPosition, JointQuantity::kVelocity,
                                JointQuantity::kTorque};
  const char* title[] = {"joint positions", "joint velocities", "joint torques"};
  const DesignExcitationOptions& limits = req.options;
  for (int kind = 0; kind < 3; ++kind) {
    ColumnCurves d, b;
    d.label = "designed";
    d.values = *designed[static_cast<std::size_t>(kind)];
    b.label = "random baseline";
    b.values = *base[static_cast<std::size_t>(kind)];
    b.style = LineStyle::kDashed;
    b.line_width = 1.5;
    ColumnPlotOptions o;
    o.title = title[kind];
    o.panel_titles = CoordinateNames(req.model);
    for (Eigen::Index j = 0; j < req.model.nv(); ++j) {
      o.y_labels.push_back(JointQuantityLabel(req.model, static_cast<int>(j), what[kind]));
      const double lo = kind == 0   ? limits.q_lower[j]
                        : kind == 1 ? -limits.qd_max[j]
                                    : -limits.tau_max[j];
      const double hi = kind == 0   ? limits.q_upper[j]
                        : kind == 1 ? limits.qd_max[j]
                                    : limits.tau_max[j];
      o.reference_lines.emplace_back();
      if (std::isfinite(lo)) o.reference_lines.back().push_back({lo, "limit"});
      if (std::isfinite(hi)) o.reference_lines.back().push_back({hi, "limit"});
    }
    WriteColumnPlots((dir / file[kind]).string(), times, {d, b}, o);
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
  WriteCommandMembers(kName, &json);
  json.Member("config", req.config_path);
  WriteExciteSummary(model, options, r, &json);
  json.EndObject();
  out << "\n";
  std::cout << out.str();

  if (!req.out_dir.empty()) {
    const fs::path dir = req.out_dir;
    const std::vector<std::string> names = CoordinateNames(model);
    WriteFileAtomically(dir / "report.json", out.str());
    const std::string header = std::string("motid excite ")
                                   .append(kVersion)
                                   .append(": the designed trajectory, from ")
                                   .append(req.config_path);
    const double duration = req.options.trajectory.duration;
    WriteFileAtomically(
        dir / "coefficients.yaml",
        ExcitationCoefficientsYaml(model, header, duration, *r.trajectory, design.params));
    WriteFileAtomically(
        dir / "baseline_coefficients.yaml",
        ExcitationCoefficientsYaml(model, header, duration, *r.trajectory, design.baseline_params));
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
