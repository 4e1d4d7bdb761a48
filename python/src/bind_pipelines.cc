// motid.optimize: the motion optimization of `motid optimize`, from the same config (parsed by the
// command's config layer, so keys and messages are the command's), solved by the motion library's
// continuation (SolveMotionWithContinuation) with the GIL released, progress to a Python callable.
#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "motid/bspline/trajectory_grid.h"
#include "motid/motion/continuation.h"
#include "optimize_config.h"

namespace motid::python {

namespace {

// The solve of apps/motid/optimize_command.cc (RunOptimize) without its files and pictures: the
// same grids, first guess and continuation, so the numbers are the command's.
VectorX GridTimes(double t0, double t1, double step) {
  const int n = std::max(2, static_cast<int>(std::lround((t1 - t0) / step)) + 1);
  return UniformTimes(t0, t1, n);
}

// Waypoints joined by smooth steps (zero velocity at each), fitted by least squares.
VectorX FirstGuess(const app::OptimizeRequest& req, const BSplineTrajectory& trajectory) {
  if (req.guess.empty()) return VectorX::Zero(trajectory.num_parameters());
  const VectorX t = GridTimes(trajectory.t_start(), trajectory.t_end(), 0.01);
  const auto& g = req.guess;
  MatrixX q(t.size(), req.model.nv());
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    if (t[k] <= g.front().time || t[k] >= g.back().time) {
      q.row(k) = (t[k] <= g.front().time ? g.front().q : g.back().q).transpose();
      continue;
    }
    size_t i = 0;
    while (t[k] > g[i + 1].time) ++i;
    const double s = (t[k] - g[i].time) / (g[i + 1].time - g[i].time);
    const double w = s * s * (3.0 - 2.0 * s);
    q.row(k) = ((1.0 - w) * g[i].q + w * g[i + 1].q).transpose();
  }
  return TrajectoryGrid(trajectory, t).FitPositions(q);
}

using Log = std::function<void(const std::string&)>;

py::tuple Optimize(const std::string& config_path, const Log& log) {
  app::OptimizeArgs args;
  args.common.config_path = config_path;
  const app::OptimizeRequest req = app::ResolveOptimizeRequest(args);
  const Model& model = req.model;
  auto trajectory = std::make_shared<BSplineTrajectory>(req.spline);
  const VectorX times = GridTimes(trajectory->t_start(), trajectory->t_end(), req.step);
  MotionProblem problem(model, trajectory, times, req.terms, req.problem_options);
  VectorX z = problem.InitialVariables(FirstGuess(req, *trajectory));

  // Progress goes to Python from the solver's threads: with the GIL, one line at a time.
  const auto say = [&log](const std::string& line) {
    py::gil_scoped_acquire acquire;
    log(line);
  };
  MotionContinuationOptions co;
  co.bound_scales = req.bound_scales;
  if (req.coarse_step > 0.0)
    co.coarse_times = GridTimes(trajectory->t_start(), trajectory->t_end(), req.coarse_step);
  co.step_solver = req.step_solver;
  co.final_solver = req.final_solver;
  int solve = 0, num_solves = 1;
  co.on_step = [&](int index, int num, int samples) {
    solve = index;
    num_solves = num;
    say("solve " + std::to_string(index + 1) + "/" + std::to_string(num) + " on " +
        std::to_string(samples) + " samples");
  };
  const auto progress = [&](int stage, int iteration, double cost) {
    if (req.progress_every > 0 && iteration % req.progress_every == 0) {
      std::ostringstream line;
      line << "solve " << solve + 1 << "/" << num_solves << " stage " << stage + 1 << " iteration "
           << iteration << " cost " << cost;
      say(line.str());
    }
    return true;
  };
  co.step_solver.progress = progress;
  co.final_solver.progress = progress;

  MotionContinuationSummary summary;
  MatrixX q, qd, qdd, tau;
  {
    py::gil_scoped_release release;
    summary = SolveMotionWithContinuation(model, trajectory, times, req.terms, req.problem_options,
                                          co, &z);
    problem.Sample(z, &q, &qd, &qdd, &tau);
  }
  if (!q.allFinite() || !tau.allFinite())
    throw std::runtime_error("the optimized trajectory has non-finite values");

  const MotionSolverSummary& fin = summary.final_solve();
  py::dict s;
  s["config"] = req.config_path;
  s["model"] = model.name();
  s["nv"] = model.nv();
  s["iterations"] = summary.iterations;
  s["wall_time_s"] = summary.wall_time_s;
  s["cost"] = fin.final_cost;
  s["penalty_weight"] = fin.penalty_weight;
  s["converged"] = fin.converged;
  py::list solves;
  for (const MotionSolverSummary& one : summary.solves) {
    py::dict d;
    d["iterations"] = one.iterations;
    d["penalty_stages"] = one.stages;
    d["penalty_weight"] = one.penalty_weight;
    d["cost"] = one.final_cost;
    d["converged"] = one.converged;
    d["wall_time_s"] = one.wall_time_s;
    solves.append(d);
  }
  s["solves"] = solves;
  py::list terms;
  for (size_t t = 0; t < problem.terms().size(); ++t) {
    const TermReport& r = fin.terms[t];
    py::dict d;
    d["name"] = r.name;
    d["kind"] = problem.terms()[t].kind == TermKind::kTarget ? "target" : "bounds";
    d["cost"] = r.cost;
    d["max_violation"] = r.max_violation;
    d["worst_time_s"] = r.worst_time;
    d["min_value"] = r.min_value;
    d["max_value"] = r.max_value;
    terms.append(d);
  }
  s["terms"] = terms;
  VectorX params;
  MatrixX anchors;
  problem.Decode(z, &params, &anchors);
  py::dict arrays;
  arrays["times"] = times;
  arrays["parameters"] = params;
  arrays["anchors"] = anchors;
  arrays["q"] = q;
  arrays["qd"] = qd;
  arrays["qdd"] = qdd;
  arrays["tau"] = tau;
  return py::make_tuple(s, arrays);
}

}  // namespace

void BindPipelines(py::module_& m) {
  m.def("_optimize", &Optimize, py::arg("config_path"), py::arg("log"),
        "_optimize(config_path, log) -> (summary, arrays); motid.optimize() wraps it.");
}

}  // namespace motid::python
