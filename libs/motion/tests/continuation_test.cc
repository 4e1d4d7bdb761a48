// Continuation on bounds, and the finite-difference gradient option of the solver.
#include <gtest/gtest.h>

#include <memory>

#include "motid/bspline/bspline_trajectory.h"
#include "motid/bspline/trajectory_grid.h"
#include "motid/core/error.h"
#include "motid/model/builders.h"
#include "motid/motion/continuation.h"
#include "via_problem.h"

namespace motid {
namespace {

using testing::ViaProblem;

TEST(SolveMotionWithContinuation, RelaxedStepsThenTrueBoundsOnTheFinalGrid) {
  ViaProblem p(0.3);
  MotionProblemOptions po;
  po.penalty_margin = 0.01;
  MotionContinuationOptions co;
  co.bound_scales = {{}, {10.0, 3.0}};  // the torque limit: 3, then 0.9, then the true 0.3
  co.coarse_times = UniformTimes(0.0, p.trajectory->t_end(), 27);
  co.step_solver.max_iterations = 300;
  co.final_solver.max_iterations = 500;
  co.final_solver.target_tolerance = 1e-3;
  std::vector<int> grid_sizes;
  co.on_step = [&](int step, int num, int samples) {
    EXPECT_EQ(step, static_cast<int>(grid_sizes.size()));
    EXPECT_EQ(num, 3);
    grid_sizes.push_back(samples);
  };
  const VectorX times = UniformTimes(0.0, p.trajectory->t_end(), 131);
  MotionProblem initial(p.model, p.trajectory, times, p.terms, po);
  VectorX z = initial.InitialVariables(VectorX::Zero(p.trajectory->num_parameters()));
  const MotionContinuationSummary s =
      SolveMotionWithContinuation(p.model, p.trajectory, times, p.terms, po, co, &z);
  ASSERT_EQ(s.solves.size(), 3u);
  EXPECT_EQ(grid_sizes, (std::vector<int>{27, 27, 131}));
  // The first step's optimum uses more torque than the true limit allows (the unconstrained
  // optimum violates it), within its relaxed limit of 3.
  const TermReport& first = s.solves[0].terms[1];
  EXPECT_GT(std::max(first.max_value, -first.min_value), 0.3);
  EXPECT_LE(first.max_violation, 0.0);
  // The final solve holds the true limit on the fine grid and reaches the via point.
  EXPECT_TRUE(s.final_solve().converged) << s.final_solve().message;
  // Met, with the margin left reported as a negative violation (the torque is not zero).
  EXPECT_LT(s.final_solve().terms[1].max_violation, 0.0);
  EXPECT_GT(s.final_solve().terms[1].max_violation, -0.3);
  EXPECT_LT(s.final_solve().terms[0].max_violation, 1e-3);
  int total = 0;
  for (const auto& solve : s.solves) total += solve.iterations;
  EXPECT_EQ(s.iterations, total);
}

TEST(SolveMotionWithContinuation, RejectsBadSchedules) {
  ViaProblem p(0.3);
  const VectorX times = UniformTimes(0.0, p.trajectory->t_end(), 31);
  VectorX z = VectorX::Zero(p.trajectory->num_parameters());
  MotionContinuationOptions co;
  co.bound_scales = {{}, {2.0, -1.0}};
  EXPECT_THROW(SolveMotionWithContinuation(p.model, p.trajectory, times, p.terms, {}, co, &z),
               Error);
  co.bound_scales.assign(4, {});
  EXPECT_THROW(SolveMotionWithContinuation(p.model, p.trajectory, times, p.terms, {}, co, &z),
               Error);
  co.bound_scales.clear();
  co.coarse_times = VectorX::Constant(3, 0.5);
  EXPECT_THROW(SolveMotionWithContinuation(p.model, p.trajectory, times, p.terms, {}, co, &z),
               Error);
}

TEST(SolveMotion, FiniteDifferenceGradientFollowsTheAnalyticalPath) {
  ViaProblem p(0.3);
  MotionProblemOptions po;
  po.num_threads = 1;
  MotionProblem problem(p.model, p.trajectory, UniformTimes(0.0, p.trajectory->t_end(), 61),
                        p.terms, po);
  const VectorX z0 = problem.InitialVariables(VectorX::Zero(p.trajectory->num_parameters()));
  MotionSolverOptions so;
  so.max_iterations = 8;
  so.max_penalty_stages = 1;
  VectorX za = z0, zf = z0;
  const MotionSolverSummary a = SolveMotion(&problem, so, &za);
  so.finite_difference_gradient = true;
  const MotionSolverSummary f = SolveMotion(&problem, so, &zf);
  EXPECT_EQ(a.iterations, f.iterations);
  EXPECT_LT((za - zf).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + za.cwiseAbs().maxCoeff()));
  EXPECT_NEAR(a.final_cost, f.final_cost, 1e-6 * a.final_cost);
  EXPECT_GT((za - z0).norm(), 1e-3);  // the solver moved
  so.finite_difference_step = 0.0;
  EXPECT_THROW(SolveMotion(&problem, so, &zf), Error);
}

}  // namespace
}  // namespace motid
