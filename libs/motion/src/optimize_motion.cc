#include "motid/motion/optimize_motion.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>

#include "motid/bspline/trajectory_grid.h"
#include "motid/core/error.h"

namespace motid {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

VectorX GridTimes(double t0, double t1, double step) {
  const int n = std::max(2, static_cast<int>(std::lround((t1 - t0) / step)) + 1);
  return UniformTimes(t0, t1, n);
}

/// The initial trajectory: waypoints joined by smooth steps (zero velocity at each waypoint),
/// fitted by least squares; without waypoints, the anchors alone (all parameters zero).
VectorX InitialParameters(const std::vector<MotionWaypoint>& g, int nv,
                          const BSplineTrajectory& trajectory) {
  if (g.empty()) return VectorX::Zero(trajectory.num_parameters());
  const VectorX t = GridTimes(trajectory.t_start(), trajectory.t_end(), 0.01);
  MatrixX q(t.size(), nv);
  for (Eigen::Index k = 0; k < t.size(); ++k) {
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

MotionMeasures Measure(const MotionProblem& problem, const std::vector<TermReport>& report,
                       const MatrixX& qd, const MatrixX& qdd, const MatrixX& tau) {
  MotionMeasures m;
  m.min_link_distance = kInf;
  m.distance_bound = -kInf;
  m.worst_bound_violation = -kInf;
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
            [](const MotionMeasures::Target& a, const MotionMeasures::Target& b) {
              return a.time < b.time;
            });
  const Eigen::Index last = qd.rows() - 1;
  m.boundary_qd = std::max(qd.row(0).cwiseAbs().maxCoeff(), qd.row(last).cwiseAbs().maxCoeff());
  m.boundary_qdd = std::max(qdd.row(0).cwiseAbs().maxCoeff(), qdd.row(last).cwiseAbs().maxCoeff());
  return m;
}

}  // namespace

bool OptimizeMotionOptions::IsValid(int nv, std::string* why) const {
  if (!(std::isfinite(step) && step > 0.0)) {
    *why = "step: must be a finite time > 0 s";
    return false;
  }
  if (!(std::isfinite(coarse_step) && coarse_step >= 0.0)) {
    *why = "coarse_step: must be a finite time >= 0 s";
    return false;
  }
  for (size_t i = 0; i < guess.size(); ++i) {
    if (guess[i].q.size() != nv) {
      *why = "guess[" + std::to_string(i) + "]: q has " + std::to_string(guess[i].q.size()) +
             " values, the model " + std::to_string(nv);
      return false;
    }
    if (i > 0 && !(guess[i].time > guess[i - 1].time)) {
      *why = "guess[" + std::to_string(i) + "]: times must increase";
      return false;
    }
  }
  return true;
}

OptimizeMotionResult OptimizeMotion(const Model& model, const OptimizeMotionOptions& options) {
  std::string why;
  if (!options.IsValid(model.nv(), &why)) throw Error(why);
  const auto say = [&options](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  OptimizeMotionResult r;
  auto trajectory = std::make_shared<BSplineTrajectory>(options.spline);
  r.times = GridTimes(trajectory->t_start(), trajectory->t_end(), options.step);
  MotionProblem problem(model, trajectory, r.times, options.terms, options.problem_options);
  r.z = problem.InitialVariables(InitialParameters(options.guess, model.nv(), *trajectory));
  say(std::to_string(problem.num_variables()) + " variables, " +
      std::to_string(options.terms.size()) + " terms, " + std::to_string(r.times.size()) +
      " samples");

  MotionContinuationOptions co;
  co.bound_scales = options.bound_scales;
  if (options.coarse_step > 0.0)
    co.coarse_times = GridTimes(trajectory->t_start(), trajectory->t_end(), options.coarse_step);
  co.step_solver = options.step_solver;
  co.final_solver = options.final_solver;
  int solve = 0, num_solves = 1;
  co.on_step = [&](int index, int num, int samples) {
    solve = index;
    num_solves = num;
    say("solve " + std::to_string(index + 1) + "/" + std::to_string(num) + " on " +
        std::to_string(samples) + " samples" +
        (index + 1 < num ? " (continuation step)" : " (final bounds)"));
  };
  const auto progress = [&](int stage, int iteration, double cost) {
    if (options.on_iteration) {
      MotionIteration it;
      it.solve = solve;
      it.num_solves = num_solves;
      it.stage = stage;
      it.iteration = iteration;
      it.cost = cost;
      options.on_iteration(it);
    } else if (options.progress_every > 0 && iteration % options.progress_every == 0) {
      std::ostringstream line;
      line << "solve " << solve + 1 << "/" << num_solves << " stage " << stage + 1 << " iteration "
           << iteration << " cost " << std::setprecision(6) << cost;
      say(line.str());
    }
    return true;
  };
  co.step_solver.progress = progress;
  co.final_solver.progress = progress;
  r.summary = SolveMotionWithContinuation(model, trajectory, r.times, options.terms,
                                          options.problem_options, co, &r.z);

  problem.Sample(r.z, &r.q, &r.qd, &r.qdd, &r.tau);
  if (!r.q.allFinite() || !r.tau.allFinite())
    throw ComputationError("the optimized trajectory has non-finite values");
  problem.Decode(r.z, &r.parameters, &r.anchors);
  r.coefficients = trajectory->Coefficients(r.parameters).transpose();
  r.report = problem.Report(r.z);
  r.measures = Measure(problem, r.report, r.qd, r.qdd, r.tau);
  // Every target at a given time (point, joint or other quantity) within the tolerance.
  for (size_t t = 0; t < options.terms.size(); ++t)
    if (options.terms[t].kind == TermKind::kTarget && options.terms[t].time >= 0.0)
      r.targets_met =
          r.targets_met && r.report[t].max_violation <= options.final_solver.target_tolerance;
  r.success = r.measures.bounds_met && r.targets_met;
  return r;
}

void WriteMotionSummaryMembers(const OptimizeMotionOptions& options,
                               const OptimizeMotionResult& result, JsonWriter* json_writer) {
  JsonWriter& json = *json_writer;
  const MotionMeasures& m = result.measures;
  const MotionContinuationSummary& s = result.summary;
  const MotionSolverSummary& final_solve = s.final_solve();
  json.Key("success");
  json.Bool(result.success);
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
              options.final_solver.finite_difference_gradient ? "finite_difference" : "analytic");
  json.Key("grid");
  json.BeginObject();
  json.Member("samples", static_cast<int>(result.times.size()));
  json.Member("step_s", options.step);
  json.Member("t_start_s", result.times[0]);
  json.Member("t_end_s", result.times[result.times.size() - 1]);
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
    json.Key("iteration_cap_reached");
    json.Bool(solve.iteration_cap_reached);
    json.Member("stopped", solve.message);
    json.Member("wall_time_s", solve.wall_time_s);
    json.EndObject();
  }
  json.EndArray();
  json.Key("terms");
  json.BeginArray();
  for (size_t t = 0; t < options.terms.size(); ++t) {
    const TermReport& r = final_solve.terms[t];
    json.BeginObject();
    json.Member("name", r.name);
    json.Member("kind", options.terms[t].kind == TermKind::kTarget ? "target" : "bounds");
    json.Member("cost", r.cost);
    json.Member("max_violation", r.max_violation);
    json.Member("worst_time_s", r.worst_time);
    json.Member("min_value", r.min_value);
    json.Member("max_value", r.max_value);
    json.EndObject();
  }
  json.EndArray();
}

}  // namespace motid
