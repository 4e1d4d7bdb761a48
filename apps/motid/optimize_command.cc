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

#include "motid/bspline/bspline_trajectory.h"
#include "motid/bspline/trajectory_grid.h"
#include "motid/cmtm/data.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/json_writer.h"
#include "motid/core/progress.h"
#include "motid/io/csv.h"
#include "motid/io/number_format.h"
#include "motid/io/trajectory_file.h"
#include "motid/model/coordinate_names.h"
#include "motid/motion/continuation.h"
#include "motid/spatial/so3.h"
#include "motid/viz/camera.h"
#include "motid/viz/plot.h"
#include "motid/viz/render.h"
#include "optimize_config.h"
#include "version.h"

namespace motid::app {

namespace {

constexpr std::string_view kName = "optimize";
constexpr double kInf = std::numeric_limits<double>::infinity();

VectorX GridTimes(double t0, double t1, double step) {
  const int n = std::max(2, static_cast<int>(std::lround((t1 - t0) / step)) + 1);
  return UniformTimes(t0, t1, n);
}

/// The initial trajectory: waypoints joined by smooth steps (zero velocity at each waypoint),
/// fitted by least squares; without waypoints, the anchors alone (all parameters zero).
VectorX InitialParameters(const OptimizeRequest& req, const BSplineTrajectory& trajectory) {
  if (req.guess.empty()) return VectorX::Zero(trajectory.num_parameters());
  const VectorX t = GridTimes(trajectory.t_start(), trajectory.t_end(), 0.01);
  MatrixX q(t.size(), req.model.nv());
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    const auto& g = req.guess;
    if (t[k] <= g.front().time) {
      q.row(k) = g.front().q.transpose();
    } else if (t[k] >= g.back().time) {
      q.row(k) = g.back().q.transpose();
    } else {
      size_t i = 0;
      while (t[k] > g[i + 1].time) ++i;
      const double s = (t[k] - g[i].time) / (g[i + 1].time - g[i].time);
      const double w = s * s * (3.0 - 2.0 * s);
      q.row(k) = ((1.0 - w) * g[i].q + w * g[i + 1].q).transpose();
    }
  }
  return TrajectoryGrid(trajectory, t).FitPositions(q);
}

// ---- results ----

struct Measures {
  struct Target {
    std::string name;
    double time, error;
  };
  std::vector<Target> targets;  ///< timed point-position targets, in time order
  double max_abs_tau_over_limit = 0.0;
  double min_link_distance = kInf, distance_bound = -kInf;
  double boundary_qd = 0.0, boundary_qdd = 0.0;
  bool bounds_met = true;
  double worst_bound_violation = -kInf;
};

Measures Measure(const MotionProblem& problem, const std::vector<TermReport>& report,
                 const MatrixX& qd, const MatrixX& qdd, const MatrixX& tau) {
  Measures m;
  const auto& terms = problem.terms();
  for (size_t t = 0; t < terms.size(); ++t) {
    const Term& term = terms[t];
    if (term.kind == TermKind::kTarget && term.time >= 0.0 &&
        term.quantity == Quantity::kPointPosition)
      m.targets.push_back({term.name, term.time, report[t].max_violation});
    if (term.kind != TermKind::kBounds) continue;
    m.bounds_met = m.bounds_met && report[t].max_violation <= 0.0;
    m.worst_bound_violation = std::max(m.worst_bound_violation, report[t].max_violation);
    if (term.quantity == Quantity::kJointTorque) {
      // |tau| / limit over the samples the term covers, from the sampled torques.
      for (Eigen::Index k = 0; k < tau.rows(); ++k) {
        if (term.time >= 0.0 && std::abs(problem.times()[k] - term.time) > 1e-12) continue;
        const double x = tau(k, term.coordinate);
        if (x > 0.0 && std::isfinite(term.upper[0]) && term.upper[0] > 0.0)
          m.max_abs_tau_over_limit = std::max(m.max_abs_tau_over_limit, x / term.upper[0]);
        if (x < 0.0 && std::isfinite(term.lower[0]) && term.lower[0] < 0.0)
          m.max_abs_tau_over_limit = std::max(m.max_abs_tau_over_limit, x / term.lower[0]);
      }
    }
    if (term.quantity == Quantity::kPointDistance) {
      m.min_link_distance = std::min(m.min_link_distance, report[t].min_value);
      m.distance_bound = std::max(m.distance_bound, term.lower[0]);
    }
  }
  std::sort(m.targets.begin(), m.targets.end(),
            [](const Measures::Target& a, const Measures::Target& b) { return a.time < b.time; });
  const Eigen::Index last = qd.rows() - 1;
  m.boundary_qd = std::max(qd.row(0).cwiseAbs().maxCoeff(), qd.row(last).cwiseAbs().maxCoeff());
  m.boundary_qdd = std::max(qdd.row(0).cwiseAbs().maxCoeff(), qdd.row(last).cwiseAbs().maxCoeff());
  return m;
}

std::string TermKindName(TermKind k) { return k == TermKind::kTarget ? "target" : "bounds"; }

void WriteSummary(const OptimizeRequest& req, const MotionProblem& problem,
                  const MotionContinuationSummary& s, const Measures& m, bool success,
                  std::ostream& out) {
  const MotionSolverSummary& final_solve = s.final_solve();
  JsonWriter json(&out);
  json.BeginObject();
  json.Member("command", kName);
  json.Member("version", kVersion);
  json.Member("config", req.config_path);
  json.Member("model", req.model.name());
  json.Member("nv", req.model.nv());
  json.Key("success");
  json.Bool(success);
  json.Key("target_errors_m");
  json.BeginArray();
  for (const auto& t : m.targets) json.Number(t.error);
  json.EndArray();
  json.Key("targets");
  json.BeginArray();
  for (const auto& t : m.targets) {
    json.BeginObject();
    json.Member("name", t.name);
    json.Member("time_s", t.time);
    json.Member("error_m", t.error);
    json.EndObject();
  }
  json.EndArray();
  json.Member("max_abs_tau_over_limit", m.max_abs_tau_over_limit);
  json.Key("min_link_distance_m");
  if (std::isfinite(m.min_link_distance)) {
    json.Number(m.min_link_distance);
  } else {
    json.Null();
  }
  if (std::isfinite(m.distance_bound)) {
    json.Member("link_distance_bound_m", m.distance_bound);
    json.Member("link_distance_violation_m", std::max(0.0, m.distance_bound - m.min_link_distance));
  }
  json.Member("boundary_max_abs_qd", m.boundary_qd);
  json.Member("boundary_max_abs_qdd", m.boundary_qdd);
  json.Key("all_bounds_met");
  json.Bool(m.bounds_met);
  json.Member("iterations", s.iterations);
  json.Member("wall_time_s", s.wall_time_s);
  json.Member("cost", final_solve.final_cost);
  json.Member("penalty_weight", final_solve.penalty_weight);
  json.Member("gradient",
              req.final_solver.finite_difference_gradient ? "finite_difference" : "analytic");
  json.Key("grid");
  json.BeginObject();
  json.Member("samples", static_cast<int>(problem.times().size()));
  json.Member("step_s", req.step);
  json.Member("t_start_s", problem.times()[0]);
  json.Member("t_end_s", problem.times()[problem.times().size() - 1]);
  json.EndObject();
  json.Key("solves");
  json.BeginArray();
  for (const auto& solve : s.solves) {
    json.BeginObject();
    json.Member("iterations", solve.iterations);
    json.Member("penalty_stages", solve.stages);
    json.Member("penalty_weight", solve.penalty_weight);
    json.Member("cost", solve.final_cost);
    json.Key("converged");
    json.Bool(solve.converged);
    json.Member("wall_time_s", solve.wall_time_s);
    json.EndObject();
  }
  json.EndArray();
  json.Key("terms");
  json.BeginArray();
  for (size_t t = 0; t < problem.terms().size(); ++t) {
    const TermReport& r = final_solve.terms[t];
    json.BeginObject();
    json.Member("name", r.name);
    json.Member("kind", TermKindName(problem.terms()[t].kind));
    json.Member("cost", r.cost);
    json.Member("max_violation", r.max_violation);
    json.Member("worst_time_s", r.worst_time);
    json.Member("min_value", r.min_value);
    json.Member("max_value", r.max_value);
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  out << '\n';
}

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

/// Returns the names of the torque plots of single joints it wrote.
std::vector<std::string> WritePictures(const OptimizeRequest& req, const MotionProblem& problem,
                                       const MatrixX& q, const MatrixX& tau,
                                       const std::filesystem::path& dir) {
  std::vector<std::string> joint_plots;
  const Model& model = req.model;
  const VectorX& times = problem.times();
  const Eigen::Index K = times.size();
  // Fig. 3: snapshots, the end-effector path and the targets.
  int ee = req.output.end_effector_link;
  Vector3 ee_offset = req.output.end_effector_offset;
  std::vector<Vector3> targets;
  for (const Term& t : problem.terms()) {
    if (t.kind != TermKind::kTarget || t.time < 0.0 || t.quantity != Quantity::kPointPosition)
      continue;
    targets.push_back(Vector3(t.target));
    if (ee < 0) ee = t.point.link, ee_offset = t.point.offset;
  }
  if (ee < 0) ee = model.num_links() - 1;
  std::vector<VectorX> all(K), snapshots;
  for (Eigen::Index k = 0; k < K; ++k) all[k] = q.row(k).transpose();
  const int n = req.output.num_snapshots;
  SnapshotOptions so;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<Eigen::Index>(std::lround(double(i) * (K - 1) / (n - 1)));
    snapshots.push_back(all[static_cast<size_t>(k)]);
    so.times.push_back(times[k]);
  }
  std::vector<Vector3> path;
  Data data(model);
  for (Eigen::Index k = 0; k < K; k += std::max<Eigen::Index>(1, K / 400)) {
    ComputeForwardKinematics(model, all[k], &data);
    path.push_back(data.pose[ee].p + data.pose[ee].R * ee_offset);
  }
  BoundingBox box = LinkOriginsBox(model, snapshots);
  for (const Vector3& p : targets) box.Extend(p);
  const Camera camera = FrameBox(box, req.output.framing);
  so.render.draw_ground = false;
  so.render.title = "motion snapshots, end-effector path and targets";
  Image image;
  RenderMotionSnapshots(model, snapshots, path, targets, camera, so, &image);
  WritePng((dir / "snapshots.png").string(), image);

  // Fig. 4: the torques of the chosen joints, with their limits.
  std::vector<int> joints = req.output.torque_plot_joints;
  if (joints.empty())
    for (int i = 0; i < model.num_links() && joints.empty(); ++i)
      if (model.link(i).nv > 0) joints.push_back(i);
  std::vector<PlotPanel> panels;
  const std::vector<double> x(times.data(), times.data() + K);
  const char* axis[] = {"x", "y", "z", "4", "5", "6"};
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& link = model.link(i);
    if (link.nv == 0) continue;
    PlotPanel panel;
    panel.options.title = link.joint_name + " torque";
    panel.options.x_label = "time [s]";
    panel.options.y_label = "torque [N m]";
    panel.options.width = 700;
    panel.options.height = 420;
    double limit = 0.0;
    for (int c = 0; c < link.nv; ++c) {
      PlotSeries series;
      series.label = link.nv == 1 ? "tau" : std::string("tau_") + axis[c];
      series.x = x;
      for (Eigen::Index k = 0; k < K; ++k) series.y.push_back(tau(k, link.idx_v + c));
      panel.series.push_back(std::move(series));
      for (const Term& t : problem.terms())
        if (t.kind == TermKind::kBounds && t.quantity == Quantity::kJointTorque &&
            t.coordinate == link.idx_v + c && t.time < 0.0 && std::isfinite(t.upper[0]))
          limit = std::max(limit, t.upper[0]);
    }
    if (limit > 0.0) {
      panel.options.reference_lines.push_back({limit, "limit"});
      panel.options.reference_lines.push_back({-limit, "-limit"});
    }
    if (std::find(joints.begin(), joints.end(), i) != joints.end()) {
      joint_plots.push_back("torque_" + link.joint_name + ".png");
      WritePlot((dir / joint_plots.back()).string(), panel.series, panel.options);
    }
    panels.push_back(std::move(panel));
  }
  WritePlotGrid((dir / "torques.png").string(), panels, 2, "joint torques");
  return joint_plots;
}

void WriteResults(const OptimizeRequest& req, const MotionProblem& problem,
                  const BSplineTrajectory& trajectory, const VectorX& z, const MatrixX& q,
                  const MatrixX& qd, const MatrixX& qdd, const MatrixX& tau,
                  const std::string& summary_json) {
  const Model& model = req.model;
  const std::filesystem::path dir(req.out_dir);
  WriteTrajectoryCsv(dir / "trajectory.csv", model, problem.times(), q, qd, qdd, tau);
  VectorX params;
  MatrixX anchors;
  problem.Decode(z, &params, &anchors);
  TimeTable coefficients;  // the control points, one row per basis, eliminated ones included
  const MatrixX c = trajectory.Coefficients(params).transpose();
  coefficients.time_label = "basis";
  coefficients.time = VectorX::LinSpaced(c.rows(), 0.0, static_cast<double>(c.rows() - 1));
  for (int j = 0; j < model.nv(); ++j) coefficients.labels.push_back(CoordinateName(model, j));
  coefficients.values = c;
  WriteCsv(dir / "coefficients.csv", coefficients);
  std::string files = "trajectory.csv, coefficients.csv, snapshots.png, ";
  for (const std::string& plot : WritePictures(req, problem, q, tau, dir))
    files.append(plot).append(", ");
  WriteFileAtomically(dir / "summary.json", summary_json);
  Progress(kName, "wrote " + files + "torques.png and summary.json in " + dir.string());
}

}  // namespace

int RunOptimize(const OptimizeRequest& req) {
  const Model& model = req.model;
  auto trajectory = std::make_shared<BSplineTrajectory>(req.spline);
  const VectorX times = GridTimes(trajectory->t_start(), trajectory->t_end(), req.step);
  MotionProblem problem(model, trajectory, times, req.terms, req.problem_options);
  VectorX z = problem.InitialVariables(InitialParameters(req, *trajectory));
  Progress(kName, "model " + req.model_spec + " (nv = " + std::to_string(model.nv()) + "), " +
                      std::to_string(problem.num_variables()) + " variables, " +
                      std::to_string(req.terms.size()) + " terms, " + std::to_string(times.size()) +
                      " samples");

  MotionContinuationOptions co;
  co.bound_scales = req.bound_scales;
  if (req.coarse_step > 0.0)
    co.coarse_times = GridTimes(trajectory->t_start(), trajectory->t_end(), req.coarse_step);
  co.step_solver = req.step_solver;
  co.final_solver = req.final_solver;
  int solve = 0, num_solves = 1;
  ProgressReporter reporter(&std::cerr, StderrProgressOptions(std::string("motid ").append(kName)));
  co.on_step = [&](int index, int num, int samples) {
    solve = index;
    num_solves = num;
    reporter.Message("solve " + std::to_string(index + 1) + "/" + std::to_string(num) + " on " +
                     std::to_string(samples) + " samples" +
                     (index + 1 < num ? " (continuation step)" : " (final bounds)"));
  };
  // progress_every N > 0: a line every N iterations; 0: throttled (about one a second).
  const auto progress = [&](int stage, int iteration, double cost) {
    const std::string detail = "solve " + std::to_string(solve + 1) + "/" +
                               std::to_string(num_solves) + " stage " + std::to_string(stage + 1) +
                               ", cost " + FormatDigits(cost, 5);
    if (req.progress_every <= 0)
      reporter.Update(iteration, 0, "iterations", detail);
    else if (iteration % req.progress_every == 0)
      reporter.Message("iteration " + std::to_string(iteration) + ", " + detail);
    return true;
  };
  co.step_solver.progress = progress;
  co.final_solver.progress = progress;
  const MotionContinuationSummary summary =
      SolveMotionWithContinuation(model, trajectory, times, req.terms, req.problem_options, co, &z);
  reporter.Finish();

  MatrixX q, qd, qdd, tau;
  problem.Sample(z, &q, &qd, &qdd, &tau);
  if (!q.allFinite() || !tau.allFinite())
    throw std::runtime_error("the optimized trajectory has non-finite values");
  const std::vector<TermReport> report = problem.Report(z);
  const Measures m = Measure(problem, report, qd, qdd, tau);
  const MotionSolverSummary& fin = summary.final_solve();
  // Every target at a given time (point, joint or other quantity) within the tolerance.
  bool targets_met = true;
  for (size_t t = 0; t < problem.terms().size(); ++t)
    if (problem.terms()[t].kind == TermKind::kTarget && problem.terms()[t].time >= 0.0)
      targets_met = targets_met && report[t].max_violation <= req.final_solver.target_tolerance;

  const bool success = m.bounds_met && targets_met;

  std::ostringstream line;
  line << "done: " << summary.iterations << " iterations in " << std::setprecision(4)
       << summary.wall_time_s << " s, cost " << fin.final_cost << "; max |tau|/limit "
       << m.max_abs_tau_over_limit << ", target errors [m]";
  for (const auto& t : m.targets) line << ' ' << t.error;
  if (std::isfinite(m.min_link_distance)) line << ", min link distance " << m.min_link_distance;
  Progress(kName, line.str());

  std::ostringstream json;
  WriteSummary(req, problem, summary, m, success, json);
  std::cout << json.str();
  std::cout.flush();
  if (!req.out_dir.empty()) {
    try {
      WriteResults(req, problem, *trajectory, z, q, qd, qdd, tau, json.str());
    } catch (const Error& e) {
      // The input was valid: failing to write the results is a failed computation (exit 1).
      throw std::runtime_error(e.what());
    }
  }
  if (!success) {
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
      ->type_name("N")
      ->check(CLI::NonNegativeNumber);
  command->footer(
      "The config sets model, trajectory, grid, terms, solver and output; see "
      "docs/apps.md and data/examples/spherical5.yaml.");
  return [args] { return RunOptimize(ResolveOptimizeRequest(*args)); };
}

}  // namespace motid::app
