// The coupled joint (OpenSim CustomJoint): inverse dynamics against an independent recursion (the
// joint as a chain of its elementary axes), its motion against differences in time, the revolute
// and prismatic joints that linear functions reduce it to, and no allocation. The Jacobian tests
// of jacobians_test.cc run on the coupled test models too (automatic differentiation of that
// recursion, central differences, the paper's block form).
#include <gtest/gtest.h>

#include <random>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/jacobians.h"
#include "motid/cmtm/kinematics.h"
#include "motid/model/builders.h"
#include "motid/spatial/so3.h"
#include "motid/testing/finite_difference.h"
#include "motid/testing/malloc_counter.h"
#include "motid/testing/random_state.h"
#include "motid/testing/templated_rnea.h"
#include "motid/testing/test_models.h"

namespace motid {
namespace {

using testing::CentralDifference;
using testing::MaxError;

TEST(CoupledJoint, TestModelsContainCoupledJoints) {
  for (const Model& m : testing::CoupledTestModels())
    EXPECT_TRUE(testing::HasCoupledJoint(m)) << m.name();
}

TEST(CoupledJoint, InverseDynamicsMatchesIndependentRecursion) {
  for (const Model& model : testing::CoupledTestModels()) {
    const testing::State s = testing::RandomState(model, 11);
    Data d(model);
    const VectorX tau = ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &d);
    const VectorX ref = testing::InverseDynamicsT<double>(model, s.q, s.qd, s.qdd);
    EXPECT_LT(MaxError(tau, ref), 1e-12) << model.name();
    // The CMTM product gives the same motion as the recursion.
    Data dk(model), dx(model);
    ComputeForwardKinematics(model, s.q, s.qd, s.qdd, &dk);
    ComputeForwardKinematicsByCmtm(model, s.q, s.qd, s.qdd, &dx);
    for (int i = 0; i < model.num_links(); ++i) {
      EXPECT_LT((dk.pose[i].Matrix() - dx.pose[i].Matrix()).norm(), 1e-12);
      EXPECT_LT((dk.v[i] - dx.v[i]).norm(), 1e-12);
      EXPECT_LT((dk.vdot[i] - dx.vdot[i]).norm(), 1e-12);
    }
  }
}

// The library's K(q) is the body Jacobian of A_J(q), and v_rel, vdot_rel are the time
// derivatives along q(t) (central differences in time).
TEST(CoupledJoint, MotionIsTheDerivativeOfTheTransform) {
  for (int n = 1; n <= 6; ++n) {
    const CoupledJoint j = RandomCoupledJoint(n, 40 + n);
    std::mt19937_64 rng(n);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    VectorX q(n), qd(n), qdd(n);
    for (int k = 0; k < n; ++k) q[k] = u(rng), qd[k] = u(rng), qdd[k] = u(rng);
    CoupledJointMotion m;
    ComputeCoupledJointMotion(j, q.data(), qd.data(), qdd.data(), &m);
    const double h = 1e-5;
    auto at = [&](double t) {
      const VectorX qt = q + t * qd + 0.5 * t * t * qdd;
      return CoupledJointTransform(j, qt.data());
    };
    auto twist = [&](double t) {
      const VectorX qt = q + t * qd + 0.5 * t * t * qdd, qdt = qd + t * qdd;
      CoupledJointMotion mt;
      ComputeCoupledJointMotion(j, qt.data(), qdt.data(), qdd.data(), &mt);
      return Vector6(mt.v_rel);
    };
    // Body-frame differences A0^-1 A(+-h), central in time.
    const Transform A0 = at(0.0);
    const Transform Dm = A0.Inverse() * at(h), Dp = A0.Inverse() * at(-h);
    Vector6 v2;
    v2 << (Dm.p - Dp.p) / (2 * h), (LogSO3(Dm.R) - LogSO3(Dp.R)) / (2 * h);
    EXPECT_LT((m.v_rel - v2).norm(), 1e-7) << n;
    EXPECT_LT((m.vdot_rel - (twist(h) - twist(-h)) / (2 * h)).norm(), 1e-7) << n;
    EXPECT_LT((m.K.leftCols(n) * qd - m.v_rel).norm(), 1e-14);
  }
}

// A coupled joint whose functions are f = q on one axis per coordinate is the chain of revolute
// and prismatic joints it describes (translations first, along parent axes; then rotations).
TEST(CoupledJoint, LinearFunctionsEqualRevoluteAndPrismaticJoints) {
  const Vector3 ax[6] = {Vector3(0, 0, 1), Vector3(1, 0, 0), Vector3(0, 1, 0),
                         Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(0, 0, 1)};
  const SpatialInertia I(2.0, Vector3(0.1, 0.2, -0.1), Vector3(0.05, 0.04, 0.03).asDiagonal());
  const SpatialInertia I2(1.0, Vector3(0.0, -0.1, 0.3), Vector3(0.02, 0.03, 0.01).asDiagonal());
  const Transform place(ExpSO3(Vector3(0.1, 0.2, -0.3)), Vector3(0.2, 0.1, 0.9));
  const Transform knee(ExpSO3(Vector3(0.0, 0.3, 0.0)), Vector3(0.0, 0.0, -0.4));
  // Coupled: a 6-coordinate pelvis and a 1-coordinate knee (rotation about y, q2 = 2 q + 0.1).
  CoupledJoint pelvis;
  pelvis.num_coordinates = 6;
  // Coordinate order: rotations 0-2, translations 3-5 (as OpenSim lists them).
  for (int k = 0; k < 6; ++k) pelvis.axes[k] = {ax[k], k, LinearFunction(1.0, 0.0)};
  CoupledJoint hinge;
  hinge.num_coordinates = 1;
  for (int k = 0; k < 6; ++k) hinge.axes[k] = {ax[k], -1, ConstantFunction(0.0)};
  hinge.axes[1] = {Vector3(0, 1, 0), 0, LinearFunction(2.0, 0.1)};
  ModelBuilder bc("coupled");
  bc.AddLink("pelvis", -1, pelvis, place, I);
  bc.AddLink("shank", 0, hinge, knee, I2);
  const Model coupled = bc.Finalize();
  // Elementary: prismatic x3 and revolute x3 on massless links, then the knee.
  ModelBuilder be("elementary");
  int p = -1;
  for (int k = 3; k < 6; ++k)
    p = be.AddLink(std::string(1, 't').append(std::to_string(k)), p, PrismaticJoint{ax[k]},
                   k == 3 ? place : Transform(), SpatialInertia());
  for (int k = 0; k < 3; ++k)
    p = be.AddLink(k == 2 ? std::string("pelvis") : std::string(1, 'r').append(std::to_string(k)),
                   p, RevoluteJoint{ax[k]}, Transform(), k == 2 ? I : SpatialInertia());
  be.AddLink("shank", p, RevoluteJoint{Vector3(0, 1, 0)}, knee, I2);
  const Model elementary = be.Finalize();
  // q_coupled = [r0 r1 r2 t3 t4 t5 k]; q_elementary = [t3 t4 t5 r0 r1 r2 k'] with k' = 2k + 0.1.
  const testing::State s = testing::RandomState(coupled, 3);
  MatrixX P = MatrixX::Zero(7, 7);  // q_e = P q_c + offset
  for (int k = 0; k < 3; ++k) P(k, 3 + k) = 1.0, P(3 + k, k) = 1.0;
  P(6, 6) = 2.0;
  VectorX off = VectorX::Zero(7);
  off[6] = 0.1;
  const VectorX qe = P * s.q + off, qde = P * s.qd, qdde = P * s.qdd;
  Data dc(coupled), de(elementary);
  const VectorX tau_c = ComputeInverseDynamics(coupled, s.q, s.qd, s.qdd, &dc);
  const VectorX tau_e = ComputeInverseDynamics(elementary, qe, qde, qdde, &de);
  // Same links, same motion; torques map by P^T (virtual work).
  EXPECT_LT((dc.pose[1].Matrix() - de.pose[6].Matrix()).norm(), 1e-12);
  EXPECT_LT((dc.pose[0].Matrix() - de.pose[5].Matrix()).norm(), 1e-12);
  EXPECT_LT((dc.v[1] - de.v[6]).norm(), 1e-12);
  EXPECT_LT((dc.vdot[1] - de.vdot[6]).norm(), 1e-12);
  EXPECT_LT((tau_c - P.transpose() * tau_e).norm(), 1e-10);
  // The torque Jacobians: dtau_c/dx_c = P^T dtau_e/dx_e blockdiag(P).
  ComputeJacobianTerms(coupled, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &dc);
  ComputeJacobianTerms(elementary, qe, qde, qdde, JacobianTermsKind::kDynamics, &de);
  MatrixX Jc(7, 21), Je(7, 21), Pb = MatrixX::Zero(21, 21);
  for (int b = 0; b < 3; ++b) Pb.block(7 * b, 7 * b, 7, 7) = P;
  GetTorqueJacobian(coupled, &dc, JacobianVariables::kCoordinates, Jc);
  GetTorqueJacobian(elementary, &de, JacobianVariables::kCoordinates, Je);
  EXPECT_LT(MaxError(Jc, P.transpose() * Je * Pb), 1e-10);
  MatrixX Mc(18, 21), Me(18, 21);
  GetLinkMotionJacobian(coupled, dc, 1, JacobianVariables::kCoordinates, Mc);
  GetLinkMotionJacobian(elementary, de, 6, JacobianVariables::kCoordinates, Me);
  EXPECT_LT(MaxError(Mc, Me * Pb), 1e-12);
}

#if MOTID_MALLOC_COUNTER_AVAILABLE
TEST(CoupledJoint, HotPathsDoNotAllocate) {
  const Model model = testing::CoupledTestModels().back();
  const testing::State s = testing::RandomState(model, 1);
  const int nv = model.nv();
  Data d(model);
  MatrixX full(nv, 3 * nv), rows(model.link(2).nv, 3 * nv), N(6, 3 * nv), J(18, 3 * nv);
  VectorX g = VectorX::Ones(nv), out(3 * nv);
  testing::MallocCounter counter;
  ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &d);
  ComputeForwardKinematics(model, s.q, s.qd, s.qdd, &d);
  ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &d);
  GetTorqueJacobian(model, &d, JacobianVariables::kCoordinates, full);
  GetTorqueJacobianRows(model, d, 2, JacobianVariables::kCoordinates, rows);
  GetTorqueJacobianTransposeProduct(model, &d, g, JacobianVariables::kCoordinates, out);
  GetJointForceJacobian(model, d, 1, JacobianVariables::kCoordinates, N);
  GetLinkForceJacobian(model, d, 3, JacobianVariables::kCoordinates, N);
  GetLinkMotionJacobian(model, d, 3, JacobianVariables::kCoordinates, J);
  EXPECT_EQ(counter.count(), 0);
}
#endif

}  // namespace
}  // namespace motid
