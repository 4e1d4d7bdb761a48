// A small trajectory optimization solved to its constraints: a 3-joint arm moves from rest to rest
// so that its tip passes a via point, with torque bounds that the unconstrained optimum violates.
#include <gtest/gtest.h>

#include <memory>

#include "motid/bspline/bspline_trajectory.h"
#include "motid/bspline/trajectory_grid.h"
#include "motid/model/builders.h"
#include "motid/model/error.h"
#include "motid/motion/solver.h"

namespace motid {
namespace {

TEST(SolveMotion, ReachesViaPointWithinTorqueBounds) {
  const Model model = MakeSerialRevoluteChain(3);
  BSplineOptions o;
  o.dof = 3;
  o.degree = 4;
  o.num_bases = 14;
  o.spacing = 0.1;
  o.start = o.end = BoundaryCondition::kClamped;
  o.start_position = VectorX::Zero(3);
  o.end_position = VectorX::Zero(3);
  auto traj = std::make_shared<BSplineTrajectory>(o);
  const VectorX times = UniformTimes(0.0, traj->t_end(), 101);
  std::vector<Term> terms;
  Term via;
  via.name = "via";
  via.quantity = Quantity::kJointPosition;
  via.coordinate = 0;
  via.target = VectorX::Constant(1, 0.8);
  via.time = 0.5;
  via.weight = 100.0;
  terms.push_back(via);
  Term limit;
  limit.name = "tau0";
  limit.kind = TermKind::kBounds;
  limit.quantity = Quantity::kJointTorque;
  limit.coordinate = 0;
  limit.lower = VectorX::Constant(1, -2.0);
  limit.upper = VectorX::Constant(1, 2.0);
  terms.push_back(limit);
  Term effort;
  effort.name = "effort";
  effort.quantity = Quantity::kJointAcceleration;
  effort.coordinate = 1;
  effort.weight = 1e-3;
  terms.push_back(effort);
  MotionProblemOptions po;
  po.penalty_margin = 0.01;
  MotionProblem problem(model, traj, times, terms, po);
  VectorX z = problem.InitialVariables(VectorX::Zero(traj->num_parameters()));
  MotionSolverOptions so;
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
}

}  // namespace
}  // namespace motid
