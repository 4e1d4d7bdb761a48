// Floating-base identification from the base rows alone (Ayusawa, Venture & Nakamura 2014) on
// simulated humanoid data: force-plate wrenches against the free joint's inverse dynamics, the
// same identifiable parameters as the whole body, recovery without joint torques.
#include <random>

#include <gtest/gtest.h>

#include <Eigen/QR>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/ident/base_parameters.h"
#include "motid/ident/estimation.h"
#include "motid/ident/floating_base.h"
#include "motid/ident/regressor.h"
#include "motid/model/builders.h"
#include "motid/testing/expect_error.h"
#include "motid/testing/random_state.h"

namespace motid {
namespace {

TEST(FloatingBase, PlatesGiveTheFreeJointWrench) {
  const Model model = MakeHumanoid();
  RegressorData rd(model, {});
  Data d(model);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int seed = 1; seed <= 5; ++seed) {
    const testing::State s = testing::RandomState(model, seed);
    const VectorX tau = ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &d);
    ComputeRegressor(model, s.q, s.qd, s.qdd, &rd);
    const Transform& root = rd.kinematics.pose[0];
    // The world wrench about the origin, shared by two plates at their own points.
    const Vector6 total = root.ActForce(tau.head<6>());
    ForcePlateSample left, right;
    left.point = Vector3(0.1, 0.1, 0.0);
    right.point = Vector3(0.1, -0.1, 0.0);
    left.force = 0.5 * total.head<3>() + Vector3(u(rng), u(rng), u(rng));
    right.force = total.head<3>() - left.force;
    left.moment = Vector3(u(rng), u(rng), u(rng));
    right.moment = total.tail<3>() - left.moment - left.point.cross(left.force) -
                   right.point.cross(right.force);
    const Vector6 base = BaseWrenchFromPlates(root, {left, right});
    EXPECT_LT((base - tau.head<6>()).norm(), 1e-9 * tau.head<6>().norm());
  }
  testing::ExpectError([] { FloatingBaseRows(MakeSerialRevoluteChain(3)); }, "free joint");
}

TEST(FloatingBase, BaseRowsIdentifyTheWholeBodyParameters) {
  const Model model = MakeHumanoid();
  const std::vector<int> rows = FloatingBaseRows(model);
  const BaseParameters from_base = ComputeBaseParameters(model, {}, 120, 5, rows);
  const BaseParameters from_all = ComputeBaseParameters(model, {}, 30, 5);
  EXPECT_EQ(from_base.rank(), from_all.rank());
  EXPECT_GT(from_base.rank(), 100);

  // Simulated run: wrench measurements only, with noise; the base parameters within 4 sigma.
  const int samples = 400;
  RegressorData rd(model, {});
  MatrixX W(6 * samples, NumRegressorColumns(model, {}));
  VectorX w(6 * samples);
  std::mt19937_64 rng(8);
  std::normal_distribution<double> noise(0.0, 0.5);
  const VectorX phi = StandardParameters(model, {});
  VectorX q, qd, qdd;
  for (int k = 0; k < samples; ++k) {
    RandomIdentificationState(model, 5000 + k, &q, &qd, &qdd);
    const MatrixX& Y = ComputeRegressor(model, q, qd, qdd, &rd);
    W.middleRows(6 * k, 6) = Y.topRows(6);
    const Vector6 truth = Y.topRows(6) * phi;
    for (int r = 0; r < 6; ++r) w[6 * k + r] = truth[r] + noise(rng);
  }
  const LeastSquaresResult r = SolveLeastSquares(from_base.BaseRegressor(W), w, 6);
  const VectorX beta = from_base.ToBase(phi);
  int worst = -1;
  double worst_ratio = 0.0;
  for (int k = 0; k < beta.size(); ++k) {
    const double ratio = std::abs(r.beta[k] - beta[k]) / r.std_dev[k];
    if (ratio > worst_ratio) worst_ratio = ratio, worst = k;
  }
  EXPECT_LT(worst_ratio, 4.5) << from_base.expressions[worst];
  EXPECT_NEAR(r.channel_sigma.mean(), 0.5, 0.05);
}

}  // namespace
}  // namespace motid
