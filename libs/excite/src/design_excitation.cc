#include "motid/excite/design_excitation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "motid/bspline/bspline_trajectory.h"
#include "motid/bspline/fourier_trajectory.h"
#include "motid/bspline/trajectory_grid.h"
#include "motid/core/error.h"
#include "motid/core/format.h"
#include "motid/motion/problem.h"

namespace motid {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

VectorX RateTimes(double duration, double rate_hz) {
  const int n = std::max(2, static_cast<int>(std::lround(duration * rate_hz)) + 1);
  return UniformTimes(0.0, duration, n);
}

// The trajectory and, in `rest_params`, its parameters resting at the start posture.
std::shared_ptr<const JointTrajectory> MakeTrajectory(int nv, const ExcitationTrajectoryOptions& t,
                                                      VectorX* rest_params) {
  std::string why;
  if (t.kind == ExcitationTrajectoryKind::kFourier) {
    FourierOptions o;
    o.dof = nv;
    o.num_harmonics = t.harmonics;
    const double hz = t.base_frequency_hz > 0.0 ? t.base_frequency_hz : 1.0 / t.duration;
    o.base_frequency = 2.0 * std::numbers::pi * hz;
    o.t_end = t.duration;
    o.rest_at_ends = true;
    o.start_position = t.start_position;
    if (!o.IsValid(&why)) throw Error("trajectory: " + why);
    auto trajectory = std::make_shared<FourierTrajectory>(o);
    MatrixX c = MatrixX::Zero(nv, 2 * t.harmonics + 1);
    c.col(0) = t.start_position;
    *rest_params = trajectory->ParametersFromCoefficients(c);
    return trajectory;
  }
  BSplineOptions o;
  o.dof = nv;
  o.degree = t.degree;
  o.spacing = t.spacing;
  o.num_bases = BSplineNumBases(t.degree, 0.0, t.duration, t.spacing);
  o.start = o.end = BoundaryCondition::kClamped;
  o.start_position = o.end_position = t.start_position;
  if (!o.IsValid(&why)) throw Error("trajectory: " + why);
  auto trajectory = std::make_shared<BSplineTrajectory>(o);
  *rest_params = trajectory->ParametersFromCoefficients(t.start_position.replicate(1, o.num_bases));
  return trajectory;
}

ExcitationGradientCheck CheckGradient(const RegressorCriterion& criterion, const VectorX& params) {
  ExcitationGradientCheck check;
  const int n = criterion.num_parameters();
  VectorX g_analytic, g_fd(n);
  auto t0 = Clock::now();
  criterion.Evaluate(params, &g_analytic);
  check.analytic_s = SecondsSince(t0);
  t0 = Clock::now();
  VectorX a = params;
  for (int i = 0; i < n; ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(a[i]));
    a[i] = params[i] + h;
    const double up = criterion.Evaluate(a, nullptr);
    a[i] = params[i] - h;
    const double down = criterion.Evaluate(a, nullptr);
    a[i] = params[i];
    g_fd[i] = (up - down) / (2.0 * h);
  }
  check.finite_difference_s = SecondsSince(t0);
  check.max_relative_difference = (g_analytic - g_fd).lpNorm<Eigen::Infinity>() /
                                  std::max(1e-300, g_fd.lpNorm<Eigen::Infinity>());
  return check;
}

}  // namespace

const char* ExcitationTrajectoryName(ExcitationTrajectoryKind kind) {
  return kind == ExcitationTrajectoryKind::kFourier ? "fourier" : "bspline";
}

bool DesignExcitationOptions::IsValid(std::string* error) const {
  const auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(trajectory.duration > 0.0) || !std::isfinite(trajectory.duration))
    return fail("trajectory duration must be finite and > 0");
  for (const double rate : {criterion_rate_hz, penalty_rate_hz, check_rate_hz, output_rate_hz})
    if (!(rate > 0.0) || !std::isfinite(rate)) return fail("sampling rates must be finite and > 0");
  return design.IsValid(error);
}

DesignExcitationResult DesignExcitation(const Model& model,
                                        const DesignExcitationOptions& options) {
  const auto clock = Clock::now();
  std::string why;
  if (!options.IsValid(&why)) throw Error("excitation design: " + why);
  const auto progress = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  const double duration = options.trajectory.duration;
  DesignExcitationResult r;
  r.base = ComputeBaseParameters(model, options.regressor, 200, 1);
  VectorX rest;
  r.trajectory = MakeTrajectory(model.nv(), options.trajectory, &rest);
  r.criterion_times = RateTimes(duration, options.criterion_rate_hz);
  const RegressorCriterion criterion(model, r.trajectory, r.criterion_times, options.regressor,
                                     r.base.independent, options.criterion);
  ExcitationProblem problem;
  problem.criterion = &criterion;
  problem.terms = JointLimitTerms(model, options.q_lower, options.q_upper, options.qd_max,
                                  options.qdd_max, options.tau_max);
  problem.terms.insert(problem.terms.end(), options.extra_terms.begin(), options.extra_terms.end());
  problem.penalty_times = RateTimes(duration, options.penalty_rate_hz);
  problem.check_times = RateTimes(duration, options.check_rate_hz);
  problem.rest_params = rest;
  r.check_times = problem.check_times;
  r.num_limit_terms = static_cast<int>(problem.terms.size());
  progress(model.name() + ": " + std::to_string(model.nv()) + " joints, " +
           std::to_string(r.base.rank()) + " base parameters, " +
           std::to_string(r.trajectory->num_parameters()) + " trajectory parameters, " +
           std::to_string(problem.terms.size()) + " limits");
  r.design = DesignExcitation(problem, options.design);
  const ExcitationDesign& design = r.design;
  progress("condition number " + FormatShortest(design.value.condition_number) +
           " (random feasible baseline " + FormatShortest(design.baseline.condition_number) +
           "), worst limit margin " + FormatShortest(design.worst_limit_margin));

  r.gradient = CheckGradient(criterion, design.params);

  r.output_times = RateTimes(duration, options.output_rate_hz);
  const MotionProblem sampler(model, r.trajectory, r.output_times, {});
  sampler.Sample(sampler.InitialVariables(design.params), &r.q, &r.qd, &r.qdd, &r.tau);
  sampler.Sample(sampler.InitialVariables(design.baseline_params), &r.baseline_q, &r.baseline_qd,
                 &r.baseline_qdd, &r.baseline_tau);
  const RegressorCriterion at_output(model, r.trajectory, r.output_times, options.regressor,
                                     r.base.independent, options.criterion);
  at_output.Evaluate(design.params, nullptr, &r.value_at_output_rate);
  const MotionProblem check(model, r.trajectory, problem.check_times, problem.terms);
  r.limits = check.Report(check.InitialVariables(design.params));
  for (const Term& t : check.terms()) r.limit_names.push_back(t.name);
  r.wall_time_s = SecondsSince(clock);
  return r;
}

}  // namespace motid
