// Forward kinematics: CMTM chain product (Eqs. 40-43) against the recursions (Eqs. 46, 48), and
// both against finite-difference time derivatives of the poses along smooth joint trajectories.
#include <gtest/gtest.h>

#include "motid/cmtm/kinematics.h"
#include "motid/model/builders.h"
#include "motid/spatial/motion.h"
#include "motid/spatial/so3.h"
#include "motid/testing/random_state.h"
#include "motid/testing/test_models.h"

namespace motid {
namespace {

TEST(ForwardKinematics, CmtmChainProductEqualsRecursion) {
  for (const Model& model : testing::MixedTestModels()) {
    const testing::State s = testing::RandomState(model, 7);
    Data a(model), b(model);
    ComputeForwardKinematics(model, s.q, s.qd, s.qdd, &a);
    ComputeForwardKinematicsByCmtm(model, s.q, s.qd, s.qdd, &b);
    for (int i = 0; i < model.num_links(); ++i) {
      EXPECT_LT((a.pose[i].Matrix() - b.pose[i].Matrix()).norm(), 1e-12) << model.name();
      EXPECT_LT((a.v[i] - b.v[i]).norm(), 1e-12) << model.name();
      EXPECT_LT((a.vdot[i] - b.vdot[i]).norm(), 1e-11) << model.name();
    }
  }
}

TEST(ForwardKinematics, PoseOnlyMatchesFullPass) {
  const Model model = MakeHumanoid();
  const testing::State s = testing::RandomState(model, 3);
  Data a(model), b(model);
  ComputeForwardKinematics(model, s.q, &a);
  ComputeForwardKinematics(model, s.q, s.qd, s.qdd, &b);
  for (int i = 0; i < model.num_links(); ++i)
    EXPECT_LT((a.pose[i].Matrix() - b.pose[i].Matrix()).norm(), 1e-15);
}

// Along q(t) = q0 + t qd0 + t^2/2 qdd0: [v_i.] = A_i^-1 dA_i/dt and vdot_i = dv_i/dt.
TEST(ForwardKinematics, VelocityAndAccelerationAreTimeDerivatives) {
  for (const Model& model : testing::MixedTestModels()) {
    const testing::State s = testing::RandomState(model, 11);
    auto state_at = [&](double t, Data* d) {
      const VectorX q = s.q + t * s.qd + 0.5 * t * t * s.qdd;
      const VectorX qd = s.qd + t * s.qdd;
      ComputeForwardKinematics(model, q, qd, s.qdd, d);
    };
    Data d0(model), dp(model), dm(model);
    const double h = 1e-5;
    state_at(0.0, &d0);
    state_at(h, &dp);
    state_at(-h, &dm);
    for (int i = 0; i < model.num_links(); ++i) {
      const Matrix6 Adot = (dp.pose[i].Matrix() - dm.pose[i].Matrix()) / (2 * h);
      const Matrix6 vx = d0.pose[i].Inverse().Matrix() * Adot;
      EXPECT_LT((vx - MotionCross(d0.v[i])).norm(), 1e-8) << model.name() << " link " << i;
      EXPECT_LT((d0.vdot[i] - (dp.v[i] - dm.v[i]) / (2 * h)).norm(), 1e-7)
          << model.name() << " link " << i;
    }
  }
}

TEST(ForwardKinematics, WorldMotionOfAFallingPoint) {
  // A single prismatic joint along x moving with constant acceleration.
  ModelBuilder b;
  b.AddLink("slider", -1, PrismaticJoint{Vector3::UnitX()}, Transform(),
            SpatialInertia(1.0, Vector3::Zero(), Matrix3::Identity()));
  const Model m = b.Finalize();
  Data d(m);
  VectorX q(1), qd(1), qdd(1);
  q << 0.5;
  qd << 2.0;
  qdd << -3.0;
  ComputeForwardKinematics(m, q, qd, qdd, &d);
  const WorldMotion w = GetWorldMotion(d, 0);
  EXPECT_LT((w.position - Vector3(0.5, 0, 0)).norm(), 1e-15);
  EXPECT_LT((w.linear_velocity - Vector3(2, 0, 0)).norm(), 1e-15);
  EXPECT_LT((w.linear_acceleration - Vector3(-3, 0, 0)).norm(), 1e-15);
}

}  // namespace
}  // namespace motid
