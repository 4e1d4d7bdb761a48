// Excitation design: limit terms and feasibility scaling against direct checks, the design
// improving on its random feasible baseline while meeting every limit on the fine grid, and
// closing the loop: identification from simulated noisy torques is more accurate on the designed
// trajectory than on the random one.
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "motid/bspline/fourier_trajectory.h"
#include "motid/bspline/trajectory_grid.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/excite/design.h"
#include "motid/ident/base_parameters.h"
#include "motid/ident/estimation.h"
#include "motid/model/builders.h"
#include "motid/testing/expect_error.h"

namespace motid {
namespace {

struct ArmSetup {
  Model model = MakeSerialRevoluteChain(3, 5);
  RegressorOptions regressor{.viscous_friction = true};
  BaseParameters base = ComputeBaseParameters(model, regressor, 60, 3);
  std::shared_ptr<const FourierTrajectory> trajectory;
  VectorX qd_max, tau_max;
  ArmSetup() {
    FourierOptions o;
    o.dof = model.nv();
    o.num_harmonics = 4;
    o.base_frequency = 2.0 * std::numbers::pi / 4.0;
    o.t_end = 4.0;
    o.rest_at_ends = true;
    o.start_position = VectorX::Constant(model.nv(), 0.2);
    trajectory = std::make_shared<FourierTrajectory>(o);
    qd_max = VectorX::Constant(model.nv(), 2.0);
    tau_max = VectorX::Constant(model.nv(), 60.0);
  }
  std::vector<Term> Terms() const {
    return JointLimitTerms(model, VectorX::Constant(model.nv(), -1.5),
                           VectorX::Constant(model.nv(), 1.8), qd_max, VectorX(), tau_max);
  }
};

TEST(ExcitationDesign, JointLimitTermsAndScaling) {
  const ArmSetup s;
  const std::vector<Term> terms = s.Terms();
  ASSERT_EQ(terms.size(), 3u * s.model.nv());  // q, qd, tau per joint (no qdd limits given)
  const VectorX times = UniformTimes(0.0, 4.0, 401);
  const MotionProblem check(s.model, s.trajectory, times, terms);
  const VectorX rest = VectorX::Zero(s.trajectory->num_parameters());
  VectorX a = VectorX::Constant(rest.size(), 3.0);
  double alpha = 0.0;
  const VectorX b = ScaleToFeasible(check, rest, a, &alpha);
  EXPECT_GT(alpha, 0.0);
  EXPECT_LT(alpha, 1.0);
  EXPECT_GE(WorstLimitMargin(check, b), 0.0);
  // The scaled trajectory touches a limit: a little more violates it.
  EXPECT_LT(WorstLimitMargin(check, VectorX(1.001 * b)), 0.0);
  // Direct check of the margin against the sampled velocities.
  MatrixX q, qd, qdd;
  TrajectoryGrid(*s.trajectory, times).Evaluate(b, &q, &qd, &qdd);
  EXPECT_LE(qd.cwiseAbs().maxCoeff(), 2.0 + 1e-12);
  // A rest posture outside the position limits is rejected by name.
  const std::vector<Term> tight = JointLimitTerms(s.model, VectorX::Constant(s.model.nv(), 0.5),
                                                  VectorX(), VectorX(), VectorX(), VectorX());
  const MotionProblem bad(s.model, s.trajectory, times, tight);
  testing::ExpectError([&] { ScaleToFeasible(bad, rest, a); }, "q:");
}

// Simulated noisy torques on a trajectory, identified by least squares: the norm of the error of
// the base parameters.
double IdentificationError(const ArmSetup& s, const VectorX& params, std::uint64_t seed) {
  const VectorX times = UniformTimes(0.0, 4.0, 200);
  const TrajectoryGrid grid(*s.trajectory, times);
  MatrixX q, qd, qdd;
  grid.Evaluate(params, &q, &qd, &qdd);
  const int nv = s.model.nv();
  VectorX joint_terms = VectorX::Constant(nv, 0.3);  // viscous friction [N m s]
  const VectorX phi = StandardParameters(s.model, s.regressor, joint_terms);
  const VectorX beta_true = s.base.ToBase(phi);
  RegressorData rd(s.model, s.regressor);
  MatrixX W(times.size() * nv, s.base.rank());
  VectorX tau(times.size() * nv);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.5);  // N m
  for (int k = 0; k < times.size(); ++k) {
    const MatrixX& Y = ComputeRegressor(s.model, q.row(k).transpose(), qd.row(k).transpose(),
                                        qdd.row(k).transpose(), &rd);
    W.middleRows(k * nv, nv) = s.base.BaseRegressor(Y);
    for (int j = 0; j < nv; ++j) tau[k * nv + j] = Y.row(j).dot(phi) + noise(rng);
  }
  const LeastSquaresResult r = SolveLeastSquares(W, tau, nv);
  return (r.beta - beta_true).norm();
}

TEST(ExcitationDesign, BeatsBaselineAndImprovesIdentification) {
  const ArmSetup s;
  RegressorCriterion criterion(s.model, s.trajectory, UniformTimes(0.0, 4.0, 60), s.regressor,
                               s.base.independent);
  ExcitationProblem problem;
  problem.criterion = &criterion;
  problem.terms = s.Terms();
  problem.penalty_times = UniformTimes(0.0, 4.0, 81);
  problem.check_times = UniformTimes(0.0, 4.0, 201);
  problem.rest_params = VectorX::Zero(s.trajectory->num_parameters());
  ExcitationDesignOptions options;
  options.num_starts = 1;
  options.num_baseline = 20;
  options.max_iterations = 40;
  options.seed = 4;
  const ExcitationDesign d = DesignExcitation(problem, options);
  EXPECT_GE(d.worst_limit_margin, 0.0);
  EXPECT_GE(d.baseline_worst_limit_margin, 0.0);
  EXPECT_LT(d.value.condition_number, 0.7 * d.baseline.condition_number)
      << d.value.condition_number << " vs " << d.baseline.condition_number;
  // Deterministic for a seed, whatever the number of threads (two starts, a few iterations).
  options.num_starts = 2;
  options.max_iterations = 3;
  const ExcitationDesign d2 = DesignExcitation(problem, options);
  options.num_threads = 1;
  const ExcitationDesign d1 = DesignExcitation(problem, options);
  EXPECT_EQ((d1.params - d2.params).norm(), 0.0);
  EXPECT_EQ(d1.best_start, d2.best_start);

  // Closing the loop: the same noise level, averaged over 20 noise draws.
  double designed = 0.0, random = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    designed += IdentificationError(s, d.params, seed);
    random += IdentificationError(s, d.baseline_params, seed);
  }
  EXPECT_LT(designed, random) << designed / 3 << " vs " << random / 3;
  std::printf("cond %g (baseline %g), identification error %g (baseline %g)\n",
              d.value.condition_number, d.baseline.condition_number, designed / 20, random / 20);
}

}  // namespace
}  // namespace motid
