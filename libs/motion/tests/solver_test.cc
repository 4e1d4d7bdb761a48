// A small trajectory optimization solved to its constraints: a 3-joint arm moves from rest to rest
// so that its tip passes a via point, with torque bounds that the unconstrained optimum violates.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "motid/bspline/bspline_trajectory.h"
#include "motid/bspline/trajectory_grid.h"
#include "motid/core/error.h"
#include "motid/model/builders.h"
#include "motid/motion/solver.h"
#include "via_problem.h"

namespace motid {
namespace {

class SolveMotionByMethod : public ::testing::TestWithParam<MotionSolverMethod> {};

TEST_P(SolveMotionByMethod, ReachesViaPointWithinTorqueBounds) {
  const testing::ViaProblem p(0.3);
  const Model& model = p.model;
  const auto& traj = p.trajectory;
  const VectorX times = UniformTimes(0.0, traj->t_end(), 101);
  const std::vector<Term>& terms = p.terms;
  MotionProblemOptions po;
  po.penalty_margin = 0.01;
  MotionProblem problem(model, traj, times, terms, po);
  VectorX z = problem.InitialVariables(VectorX::Zero(traj->num_parameters()));
  MotionSolverOptions so;
  so.method = GetParam();
  so.target_tolerance = 1e-3;
  so.max_iterations = 500;
  const MotionSolverSummary summary = SolveMotion(&problem, so, &z);
  EXPECT_TRUE(summary.converged) << summary.message;
  EXPECT_LT(summary.terms[0].max_violation, 1e-3);
  EXPECT_LE(summary.terms[1].max_violation, 0.0);
  EXPECT_GT(summary.iterations, 0);
  MotionSolverOptions bad;
  bad.penalty_growth = 0.5;
  EXPECT_THROW(SolveMotion(&problem, bad, &z), Error);
  bad = so;
  bad.lm_initial_damping = 0.0;
  EXPECT_THROW(SolveMotion(&problem, bad, &z), Error);
}

// A summary never says more than the solve did: a stage cut off by its iteration cap is not
// converged even when the tolerances are met, and a solve that cannot start counts no iterations
// and no cost (Ceres' -1 and its iteration 0 would read as -6 iterations over six stages).
TEST_P(SolveMotionByMethod, SummariesSayWhenTheCapOrTheStartStoppedTheSolve) {
  const testing::ViaProblem p(0.3);
  const auto& traj = p.trajectory;
  MotionProblem problem(p.model, traj, UniformTimes(0.0, traj->t_end(), 41), p.terms, {});
  const VectorX z0 = problem.InitialVariables(VectorX::Zero(traj->num_parameters()));
  MotionSolverOptions so;
  so.method = GetParam();
  so.max_iterations = 2;
  so.max_penalty_stages = 1;
  so.target_tolerance = 1e9;  // met at once: only the cap can stop the stage
  so.violation_tolerance = 1e9;
  so.function_tolerance = so.gradient_tolerance = so.parameter_tolerance = 1e-300;
  VectorX z = z0;
  const MotionSolverSummary capped = SolveMotion(&problem, so, &z);
  EXPECT_EQ(capped.iterations, 2) << capped.message;
  EXPECT_TRUE(capped.iteration_cap_reached) << capped.message;
  EXPECT_FALSE(capped.converged);

  so.max_iterations = 50;
  so.max_penalty_stages = 6;
  so.target_tolerance = 1e-12;
  so.violation_tolerance = 0.0;
  z = VectorX::Constant(z0.size(), std::numeric_limits<double>::quiet_NaN());
  const MotionSolverSummary failed = SolveMotion(&problem, so, &z);
  EXPECT_EQ(failed.iterations, 0) << failed.message;
  EXPECT_TRUE(std::isnan(failed.final_cost)) << failed.final_cost;
  EXPECT_FALSE(failed.converged);
  EXPECT_FALSE(failed.iteration_cap_reached);
  EXPECT_FALSE(failed.message.empty());
}

INSTANTIATE_TEST_SUITE_P(Methods, SolveMotionByMethod,
                         ::testing::Values(MotionSolverMethod::kLbfgs,
                                           MotionSolverMethod::kLevenbergMarquardt));

}  // namespace
}  // namespace motid
