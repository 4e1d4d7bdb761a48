// A small trajectory optimization solved to its constraints: a 3-joint arm moves from rest to rest
// so that its tip passes a via point, with torque bounds that the unconstrained optimum violates.
#include <gtest/gtest.h>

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

INSTANTIATE_TEST_SUITE_P(Methods, SolveMotionByMethod,
                         ::testing::Values(MotionSolverMethod::kLbfgs,
                                           MotionSolverMethod::kLevenbergMarquardt));

}  // namespace
}  // namespace motid
