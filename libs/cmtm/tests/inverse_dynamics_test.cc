// Inverse dynamics (Eqs. 13, 38, 39): power balance, spherical = three revolute joints, the free
// base's wrench against the momentum rate, and no heap allocation once Data exists.
#include <gtest/gtest.h>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/kinematics.h"
#include "motid/model/builders.h"
#include "motid/spatial/so3.h"
#include "motid/testing/malloc_counter.h"
#include "motid/testing/random_state.h"
#include "motid/testing/test_models.h"

namespace motid {
namespace {

// Total energy KE + PE along q(t) = q0 + t qd0 + t^2/2 qdd0.
double Energy(const Model& model, const VectorX& q, const VectorX& qd, Data* d) {
  const VectorX zero = VectorX::Zero(model.nv());
  ComputeForwardKinematics(model, q, qd, zero, d);
  double pe = 0.0;
  for (int i = 0; i < model.num_links(); ++i) {
    const SpatialInertia& I = model.link(i).inertia;
    const Vector3 c_world = d->pose[i].p + d->pose[i].R * I.com();
    pe -= I.mass() * model.gravity().dot(c_world);
  }
  return ComputeKineticEnergy(model, *d) + pe;
}

// sum_j psi_j . tau_j = d(KE + PE)/dt: tau is dual to psi (for rotation vectors, not to qd).
TEST(InverseDynamics, PowerBalance) {
  for (const Model& model : testing::MixedTestModels()) {
    const testing::State s = testing::RandomState(model, 5);
    Data d(model);
    const VectorX tau = ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &d);
    const double power = tau.dot(d.psi);
    const double h = 1e-5;
    auto energy_at = [&](double t) {
      return Energy(model, s.q + t * s.qd + 0.5 * t * t * s.qdd, s.qd + t * s.qdd, &d);
    };
    const double dE = (energy_at(h) - energy_at(-h)) / (2 * h);
    EXPECT_NEAR(power, dE, 1e-6 * std::max(1.0, std::abs(dE))) << model.name();
  }
}

// A spherical joint equals three revolute joints (x, y, z) about one point with massless
// intermediate links, at the state with the same relative motion.
TEST(InverseDynamics, SphericalEqualsThreeRevolutes) {
  const SpatialInertia body(2.0, Vector3(0.1, -0.05, 0.3), Vector3(0.02, 0.03, 0.01).asDiagonal());
  const Transform offset(ExpSO3(Vector3(0.2, -0.4, 0.1)), Vector3(0.1, 0.2, 0.3));
  const Transform tip(ExpSO3(Vector3(0.5, 0.1, 0.0)), Vector3(0.0, 0.0, 0.4));
  ModelBuilder bs, br;
  bs.AddLink("base", -1, RevoluteJoint{Vector3::UnitZ()}, Transform(), body);
  bs.AddLink("ball", 0, SphericalJoint{}, offset, body);
  bs.AddLink("end", 1, RevoluteJoint{Vector3::UnitY()}, tip, body);
  br.AddLink("base", -1, RevoluteJoint{Vector3::UnitZ()}, Transform(), body);
  br.AddLink("rx", 0, RevoluteJoint{Vector3::UnitX()}, offset, SpatialInertia());
  br.AddLink("ry", 1, RevoluteJoint{Vector3::UnitY()}, Transform(), SpatialInertia());
  br.AddLink("ball", 2, RevoluteJoint{Vector3::UnitZ()}, Transform(), body);
  br.AddLink("end", 3, RevoluteJoint{Vector3::UnitY()}, tip, body);
  const Model ms = bs.Finalize(), mr = br.Finalize();
  for (int seed = 0; seed < 5; ++seed) {
    const testing::State sr = testing::RandomState(mr, 100 + seed);
    Data dr(mr), ds(ms);
    ComputeInverseDynamics(mr, sr.q, sr.qd, sr.qdd, &dr);
    // Relative motion of "ball" (link 3) with respect to "base" (link 0) in the ball frame.
    const Transform A = dr.pose_rel[1] * dr.pose_rel[2] * dr.pose_rel[3];
    const Vector6 x = A.ActInverse(dr.v[0]);
    const Vector6 v_rel = dr.v[3] - x;
    const Vector6 a_rel = dr.vdot[3] - A.ActInverse(dr.vdot[0]) - MotionCross(x, v_rel);
    const Vector3 qs = LogSO3(offset.R.transpose() * A.R);
    Matrix3 Jr, Jdot;
    const Vector3 qsd = RightJacobianSO3(qs).inverse() * v_rel.tail<3>();
    ComputeRightJacobianAndRate(qs, qsd, &Jr, &Jdot);
    const Vector3 qsdd = Jr.inverse() * (a_rel.tail<3>() - Jdot * qsd);
    ASSERT_LT(v_rel.head<3>().norm(), 1e-12);
    VectorX q(5), qd(5), qdd(5);
    q << sr.q[0], qs, sr.q[4];
    qd << sr.qd[0], qsd, sr.qd[4];
    qdd << sr.qdd[0], qsdd, sr.qdd[4];
    const VectorX tau = ComputeInverseDynamics(ms, q, qd, qdd, &ds);
    EXPECT_NEAR(tau[0], dr.tau[0], 1e-10);
    EXPECT_NEAR(tau[4], dr.tau[4], 1e-10);
    EXPECT_LT((ds.f_joint[1] - dr.f_joint[3]).norm(), 1e-10);
    // Each revolute torque is its axis (in its frame) against the ball's joint moment.
    const Vector3 moment = tau.segment<3>(1);
    const Matrix3 R_ry_ball = dr.pose_rel[3].R, R_rx_ball = dr.pose_rel[2].R * dr.pose_rel[3].R;
    EXPECT_NEAR(dr.tau[3], Vector3::UnitZ().dot(moment), 1e-10);
    EXPECT_NEAR(dr.tau[2], Vector3::UnitY().dot(R_ry_ball * moment), 1e-10);
    EXPECT_NEAR(dr.tau[1], Vector3::UnitX().dot(R_rx_ball * moment), 1e-10);
  }
}

// A free root's tau is the wrench needed from outside: the world-frame rate of the total spatial
// momentum minus the gravity wrench (finite differences along the motion).
TEST(InverseDynamics, FreeBaseWrenchEqualsMomentumRate) {
  for (int seed = 1; seed <= 6; ++seed) {
    const Model model = seed == 1 ? MakeHumanoid() : MakeRandomTree(8, seed, {.free_base = true});
    const testing::State s = testing::RandomState(model, 40 + seed);
    Data d(model);
    const VectorX zero = VectorX::Zero(model.nv());
    auto momentum = [&](double t) {
      ComputeForwardKinematics(model, s.q + t * s.qd + 0.5 * t * t * s.qdd, s.qd + t * s.qdd, zero,
                               &d);
      Vector6 h = Vector6::Zero();
      for (int i = 0; i < model.num_links(); ++i)
        h += d.pose[i].ActForce(model.link(i).inertia * d.v[i]);
      return h;
    };
    const double dt = 1e-5;
    const Vector6 hdot = (momentum(dt) - momentum(-dt)) / (2 * dt);
    ComputeForwardKinematics(model, s.q, &d);
    Vector6 gravity = Vector6::Zero();  // world wrench [force; moment about the world origin]
    for (int i = 0; i < model.num_links(); ++i) {
      const SpatialInertia& I = model.link(i).inertia;
      const Vector3 f = I.mass() * model.gravity();
      gravity.head<3>() += f;
      gravity.tail<3>() += (d.pose[i].p + d.pose[i].R * I.com()).cross(f);
    }
    const Transform root = d.pose[0];
    ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &d);
    const Vector6 external = root.ActForce(d.tau.head<6>());
    EXPECT_LT((external - (hdot - gravity)).norm(), 1e-6 * std::max(1.0, hdot.norm())) << seed;
  }
}

#if MOTID_MALLOC_COUNTER_AVAILABLE
TEST(InverseDynamics, HotPathsDoNotAllocate) {
  const Model model = MakeHumanoid();
  const testing::State s = testing::RandomState(model, 1);
  Data d(model);
  testing::MallocCounter counter;
  ComputeForwardKinematics(model, s.q, &d);
  ComputeForwardKinematics(model, s.q, s.qd, s.qdd, &d);
  ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &d);
  EXPECT_EQ(counter.count(), 0);
}
#endif

}  // namespace
}  // namespace motid
