#include "optimize_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "motid/cmtm/data.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/json_writer.h"
#include "motid/core/progress.h"
#include "motid/io/csv.h"
#include "motid/io/number_format.h"
#include "motid/io/trajectory_file.h"
#include "motid/model/coordinate_names.h"
#include "motid/motion/optimize_motion.h"
#include "motid/spatial/so3.h"
#include "motid/viz/motion_figures.h"
#include "optimize_config.h"

namespace motid::app {

namespace {

constexpr std::string_view kName = "optimize";
void WriteTrajectoryCsv(const std::filesystem::path& path, const Model& model, const VectorX& times,
                        const MatrixX& q, const MatrixX& qd, const MatrixX& qdd,
                        const MatrixX& tau) {
  SampledTrajectory trajectory;
  trajectory.names = CoordinateNames(model);
  trajectory.time = times;
  trajectory.q = q;
  trajectory.qd = qd;
  trajectory.qdd = qdd;
  trajectory.tau = tau;
  WriteTrajectory(path, trajectory);
}

// Fig. 3 and 4: the end effector and targets of the timed point targets, the torque limits.
// Returns the names of the torque plots of single joints it wrote.
std::vector<std::string> WritePictures(const OptimizeRequest& req, const VectorX& times,
                                       const MatrixX& q, const MatrixX& tau,
                                       const std::filesystem::path& dir) {
  MotionFigureOptions o;
  o.num_snapshots = req.output.num_snapshots;
  o.end_effector_link = req.output.end_effector_link;
  o.end_effector_offset = req.output.end_effector_offset;
  o.framing = req.output.framing;
  o.torque_plot_joints = req.output.torque_plot_joints;
  o.torque_limits = VectorX::Zero(req.model.nv());
  for (const Term& t : req.terms) {
    if (t.kind == TermKind::kBounds && t.quantity == Quantity::kJointTorque && t.time < 0.0 &&
        std::isfinite(t.upper[0]))
      o.torque_limits[t.coordinate] = std::max(o.torque_limits[t.coordinate], t.upper[0]);
    if (t.kind != TermKind::kTarget || t.time < 0.0 || t.quantity != Quantity::kPointPosition)
      continue;
    o.targets.push_back(Vector3(t.target));
    if (o.end_effector_link < 0) {
      o.end_effector_link = t.point.link;
      o.end_effector_offset = t.point.offset;
    }
  }
  return WriteMotionFigures(dir, req.model, times, q, tau, o);
}

void WriteResults(const OptimizeRequest& req, const OptimizeMotionResult& r,
                  const std::string& summary_json) {
  const Model& model = req.model;
  const std::filesystem::path dir(req.out_dir);
  WriteTrajectoryCsv(dir / "trajectory.csv", model, r.times, r.q, r.qd, r.qdd, r.tau);
  TimeTable coefficients;  // the control points, one row per basis, eliminated ones included
  const MatrixX& c = r.coefficients;
  coefficients.time_label = "basis";
  coefficients.time = VectorX::LinSpaced(c.rows(), 0.0, static_cast<double>(c.rows() - 1));
  for (int j = 0; j < model.nv(); ++j) coefficients.labels.push_back(CoordinateName(model, j));
  coefficients.values = c;
  WriteCsv(dir / "coefficients.csv", coefficients);
  std::string files = "trajectory.csv, coefficients.csv, snapshots.png, ";
  for (const std::string& plot : WritePictures(req, r.times, r.q, r.tau, dir))
    files.append(plot).append(", ");
  WriteFileAtomically(dir / "summary.json", summary_json);
  Progress(kName, "wrote " + files + "torques.png and summary.json in " + dir.string());
}

}  // namespace

int RunOptimize(const OptimizeRequest& req) {
  OptimizeMotionOptions o = req.MotionOptions();
  ProgressReporter reporter(&std::cerr, StderrProgressOptions(std::string("motid ").append(kName)));
  bool first = true;
  o.progress = [&](const std::string& line) {
    if (!first) return reporter.Message(line);
    first = false;  // the first line counts the problem
    Progress(kName,
             "model " + req.model_spec + " (nv = " + std::to_string(req.model.nv()) + "), " + line);
  };
  // progress_every N > 0: a line every N iterations; 0: throttled (about one a second).
  o.on_iteration = [&](const MotionIteration& it) {
    const std::string detail = "solve " + std::to_string(it.solve + 1) + "/" +
                               std::to_string(it.num_solves) + " stage " +
                               std::to_string(it.stage + 1) + ", cost " + FormatDigits(it.cost, 5);
    if (req.progress_every <= 0)
      reporter.Update(it.iteration, 0, "iterations", detail);
    else if (it.iteration % req.progress_every == 0)
      reporter.Message("iteration " + std::to_string(it.iteration) + ", " + detail);
  };
  const OptimizeMotionResult r = OptimizeMotion(req.model, o);
  reporter.Finish();
  const MotionMeasures& m = r.measures;

  std::ostringstream line;
  line << "done: " << r.summary.iterations << " iterations in " << std::setprecision(4)
       << r.summary.wall_time_s << " s, cost " << r.summary.final_solve().final_cost
       << "; max |tau|/limit " << m.max_abs_tau_over_limit << ", target errors [m]";
  for (const auto& t : m.targets) line << ' ' << t.error;
  if (std::isfinite(m.min_link_distance)) line << ", min link distance " << m.min_link_distance;
  Progress(kName, line.str());

  std::ostringstream json_text;
  JsonWriter json(&json_text);
  json.BeginObject();
  WriteCommandMembers(kName, &json);
  json.Member("config", req.config_path);
  json.Member("model", req.model.name());
  json.Member("nv", req.model.nv());
  WriteMotionSummaryMembers(o, r, &json);
  json.EndObject();
  json_text << '\n';
  std::cout << json_text.str();
  std::cout.flush();
  if (!req.out_dir.empty()) {
    try {
      WriteResults(req, r, json_text.str());
    } catch (const Error& e) {
      // The input was valid: failing to write the results is a failed computation (exit 1).
      throw ComputationError(e.what());
    }
  }
  if (!r.success) {
    Progress(kName, std::string("error: the result does not meet its ") +
                        (m.bounds_met ? "targets" : "bounds") + " (see summary.json: terms)");
    return kExitFailure;
  }
  return kExitSuccess;
}

SubcommandAction AddOptimizeCommand(CLI::App* command) {
  auto args = std::make_shared<OptimizeArgs>();
  AddCommonOptions(command, &args->common);
  command
      ->add_option("--gradient", args->gradient,
                   "analytic (default, CMTM Jacobians) or finite_difference (for comparison)")
      ->type_name("KIND");
  command
      ->add_option("--max-iterations", args->max_iterations,
                   "override the iteration limit of every solve (per penalty stage)")
      ->type_name("N");
  command
      ->add_option("--threads", args->threads,
                   "override solver.threads: threads of the motion problem's evaluation (0: all)")
      ->type_name("N");
  command->footer(
      "The config sets model, trajectory, grid, terms, solver and output; see "
      "docs/apps.md and data/examples/spherical5.yaml.");
  return [args] { return RunOptimize(ResolveOptimizeRequest(*args)); };
}

}  // namespace motid::app
