// OptimizeMotion(): the whole run of `motid optimize` (grid, first guess, continuation, measures)
// on the shared via-point problem, checked against inverse dynamics and the problem's own terms.
#include "motid/motion/optimize_motion.h"

#include <sstream>

#include <gtest/gtest.h>

#include "motid/cmtm/data.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/core/error.h"
#include "via_problem.h"

namespace motid {
namespace {

OptimizeMotionOptions ViaOptions(double torque_limit) {
  const testing::ViaProblem p(torque_limit);
  OptimizeMotionOptions o;
  o.spline.dof = 3;
  o.spline.num_bases = 14;
  o.spline.spacing = 0.1;
  o.spline.start = o.spline.end = BoundaryCondition::kClamped;
  o.spline.start_position = o.spline.end_position = VectorX::Zero(3);
  o.terms = p.terms;
  o.step = 0.01;
  o.final_solver.max_iterations = 400;
  o.final_solver.target_tolerance = 1e-3;
  return o;
}

TEST(OptimizeMotion, ReachesTheViaPointWithinTheTorqueLimit) {
  const Model model = MakeSerialRevoluteChain(3);
  OptimizeMotionOptions o = ViaOptions(20.0);
  o.guess = {{0.0, VectorX::Zero(3)},
             {0.5, (VectorX(3) << 0.8, 0.0, 0.0).finished()},
             {1.0, VectorX::Zero(3)}};
  std::vector<std::string> lines;
  o.progress = [&](const std::string& line) { lines.push_back(line); };
  const OptimizeMotionResult r = OptimizeMotion(model, o);
  ASSERT_EQ(r.times.size(), 101);
  EXPECT_DOUBLE_EQ(r.times[50], 0.5);
  EXPECT_TRUE(r.success);
  EXPECT_TRUE(r.targets_met);
  EXPECT_NEAR(r.q(50, 0), 0.8, 1e-3);
  // The sampled torques are those of inverse dynamics along the sampled motion.
  Data d(model);
  for (int k : {0, 37, 100}) {
    ComputeInverseDynamics(model, r.q.row(k).transpose(), r.qd.row(k).transpose(),
                           r.qdd.row(k).transpose(), &d);
    EXPECT_LT((d.tau - r.tau.row(k).transpose()).norm(), 1e-9 * (1.0 + d.tau.norm()));
  }
  EXPECT_NEAR(r.measures.max_abs_tau_over_limit, r.tau.col(0).cwiseAbs().maxCoeff() / 20.0, 1e-12);
  EXPECT_TRUE(r.measures.bounds_met);
  EXPECT_LT(r.measures.boundary_qd, 1e-9);  // clamped rest-to-rest ends
  EXPECT_EQ(r.coefficients.cols(), 3);
  EXPECT_EQ(r.coefficients.rows(), 14);
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.front().find("variables, 3 terms, 101 samples"), std::string::npos);
  bool final_line = false;
  for (const std::string& l : lines) final_line = final_line || l.ends_with("(final bounds)");
  EXPECT_TRUE(final_line);

  std::ostringstream text;
  JsonWriter json(&text);
  json.BeginObject();
  WriteMotionSummaryMembers(o, r, &json);
  json.EndObject();
  EXPECT_NE(text.str().find("\"success\": true"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("\"samples\": 101"), std::string::npos) << text.str();
}

TEST(OptimizeMotion, RejectsWaypointsOfTheWrongSizeOrOrder) {
  const Model model = MakeSerialRevoluteChain(3);
  OptimizeMotionOptions o = ViaOptions(20.0);
  std::string why;
  o.guess = {{0.0, VectorX::Zero(2)}};
  EXPECT_FALSE(o.IsValid(model.nv(), &why));
  EXPECT_NE(why.find("guess[0]"), std::string::npos) << why;
  o.guess = {{0.5, VectorX::Zero(3)}, {0.5, VectorX::Zero(3)}};
  EXPECT_FALSE(o.IsValid(model.nv(), &why));
  EXPECT_NE(why.find("times must increase"), std::string::npos) << why;
  EXPECT_THROW(OptimizeMotion(model, o), Error);
  o.guess.clear();
  o.step = 0.0;
  EXPECT_FALSE(o.IsValid(model.nv(), &why));
}

}  // namespace
}  // namespace motid
