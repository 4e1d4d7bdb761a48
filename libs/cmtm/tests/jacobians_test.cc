// Analytical Jacobians (Sec. IV) against central differences, forward-mode automatic
// differentiation, the paper's block form (App. B), the classical recursion, and each other.
#include <gtest/gtest.h>

#include "motid/cmtm/classical_derivatives.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/jacobians.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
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

constexpr int kSeeds = 24;

// Random trees with every joint type; odd seeds with a free base. Seed 3 forces a spherical joint
// that is not at the root; the humanoid, the paper's arm and the coupled-joint trees join the set.
std::vector<Model> TestModels() {
  std::vector<Model> models;
  for (int seed = 1; seed <= kSeeds; ++seed)
    models.push_back(MakeRandomTree(4 + seed % 6, seed,
                                    {.free_base = seed % 2 == 1, .allow_fixed = seed % 3 == 0}));
  ModelBuilder b("mid_spherical");
  const SpatialInertia I(1.5, Vector3(0.1, 0.0, 0.2), Vector3(0.02, 0.03, 0.01).asDiagonal());
  b.AddLink("a", -1, RevoluteJoint{Vector3(0, 1, 1)}, Transform(), I);
  b.AddLink("b", 0, PrismaticJoint{Vector3(1, 0, 0)},
            Transform(ExpSO3(Vector3(0.3, 0.1, 0)), Vector3(0, 0, 0.3)), I);
  b.AddLink("c", 1, SphericalJoint{}, Transform(Matrix3::Identity(), Vector3(0.1, 0, 0.3)), I);
  b.AddLink("d", 2, RevoluteJoint{Vector3(1, 0, 0)},
            Transform(Matrix3::Identity(), Vector3(0, 0.2, 0.3)), I);
  b.AddLink("e", 1, RevoluteJoint{Vector3(0, 0, 1)},
            Transform(Matrix3::Identity(), Vector3(0.2, 0, 0)), I);
  models.push_back(b.Finalize());
  models.push_back(MakeSpherical5Arm().WithGravity(Vector3(0.3, -0.2, -9.81)));
  models.push_back(MakeHumanoid());
  for (Model& m : testing::CoupledTestModels()) models.push_back(std::move(m));
  return models;
}

VectorX Stack(const testing::State& s) {
  VectorX x(3 * s.q.size());
  x << s.q, s.qd, s.qdd;
  return x;
}

// Quantities of inverse dynamics as functions of x = [q; qd; qdd].
struct IdFunctions {
  const Model& model;
  mutable Data data;
  explicit IdFunctions(const Model& m) : model(m), data(m) {}
  void Run(const VectorX& x) const {
    const int nv = model.nv();
    ComputeInverseDynamics(model, x.head(nv), x.segment(nv, nv), x.tail(nv), &data);
  }
  VectorX Tau(const VectorX& x) const {
    Run(x);
    return data.tau;
  }
  VectorX JointForce(const VectorX& x, int j) const {
    Run(x);
    return data.f_joint[j];
  }
  VectorX LinkForce(const VectorX& x, int j) const {
    Run(x);
    return data.f[j];
  }
};

TEST(TorqueJacobian, MatchesFiniteDifferencesAndAutoDiff) {
  for (const Model& model : TestModels()) {
    const testing::State s = testing::RandomState(model, 77);
    const int nv = model.nv();
    Data d(model);
    ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &d);
    MatrixX full(nv, 3 * nv);
    GetTorqueJacobian(model, &d, JacobianVariables::kCoordinates, full);
    IdFunctions f(model);
    const MatrixX fd =
        CentralDifference([&](const VectorX& x) { return f.Tau(x); }, Stack(s), 1e-6);
    const MatrixX ad = testing::TorqueJacobianAutoDiff(model, s.q, s.qd, s.qdd);
    EXPECT_LT(MaxError(full, fd), 1e-6) << model.name();
    EXPECT_LT(MaxError(full, ad), 1e-10) << model.name();
    // The full Jacobian equals the stacked rows.
    for (int j = 0; j < model.num_links(); ++j) {
      const Link& L = model.link(j);
      if (L.nv == 0) continue;
      MatrixX rows(L.nv, 3 * nv);
      GetTorqueJacobianRows(model, d, j, JacobianVariables::kCoordinates, rows);
      EXPECT_LT(MaxError(rows, full.middleRows(L.idx_v, L.nv)), 1e-12) << model.name() << " " << j;
    }
  }
}

TEST(TorqueJacobian, TangentFormChainsThroughJointMaps) {
  for (const Model& model : TestModels()) {
    const testing::State s = testing::RandomState(model, 78);
    const int nv = model.nv();
    Data d(model);
    ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &d);
    MatrixX tangent(nv, 3 * nv), coords(nv, 3 * nv);
    GetTorqueJacobian(model, &d, JacobianVariables::kTangent, tangent);
    GetTorqueJacobian(model, &d, JacobianVariables::kCoordinates, coords);
    // coords = tangent * blockdiag(Q) with Q from the joint maps.
    MatrixX Qall = MatrixX::Zero(3 * nv, 3 * nv);
    for (int k = 0; k < model.num_links(); ++k) {
      const Link& L = model.link(k);
      CoordinateMap Q;
      ComputeCoordinateMap(L.joint, s.q.data() + L.idx_v, s.qd.data() + L.idx_v,
                           s.qdd.data() + L.idx_v, &Q);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          Qall.block(a * nv + L.idx_v, b * nv + L.idx_v, L.nv, L.nv) =
              Q.block(a * L.nv, b * L.nv, L.nv, L.nv);
    }
    EXPECT_LT(MaxError(coords, tangent * Qall), 1e-12) << model.name();
  }
}

TEST(JointForceJacobian, MatchesFiniteDifferencesAndOtherBranchesAreZero) {
  for (const Model& model : TestModels()) {
    const testing::State s = testing::RandomState(model, 79);
    const int nv = model.nv();
    Data d(model);
    ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &d);
    IdFunctions f(model);
    for (int j = 0; j < model.num_links(); ++j) {
      MatrixX N(6, 3 * nv), L(6, 3 * nv);
      GetJointForceJacobian(model, d, j, JacobianVariables::kCoordinates, N);
      GetLinkForceJacobian(model, d, j, JacobianVariables::kCoordinates, L);
      const MatrixX fdN =
          CentralDifference([&](const VectorX& x) { return f.JointForce(x, j); }, Stack(s), 1e-6);
      const MatrixX fdL =
          CentralDifference([&](const VectorX& x) { return f.LinkForce(x, j); }, Stack(s), 1e-6);
      EXPECT_LT(MaxError(N, fdN), 1e-6) << model.name() << " joint " << j;
      EXPECT_LT(MaxError(L, fdL), 1e-6) << model.name() << " link " << j;
      // Eq. 78, third case: joints neither on the path to the root nor in the subtree give zero.
      for (int k = 0; k < model.num_links(); ++k) {
        const Link& Lk = model.link(k);
        if (Lk.nv == 0 || model.IsAncestorOrSelf(k, j) || model.IsAncestorOrSelf(j, k)) continue;
        for (int b = 0; b < 3; ++b) {
          EXPECT_EQ(N.middleCols(b * nv + Lk.idx_v, Lk.nv).cwiseAbs().maxCoeff(), 0.0);
          EXPECT_LT(fdN.middleCols(b * nv + Lk.idx_v, Lk.nv).cwiseAbs().maxCoeff(), 1e-7);
        }
      }
    }
  }
}

// vee(A0^-1 A) for the pose-variation rows.
Vector6 PoseDifference(const Transform& A0, const Transform& A) {
  const Transform D = A0.Inverse() * A;
  Vector6 x;
  x << D.p, LogSO3(D.R);
  return x;
}

TEST(LinkMotionJacobian, MatchesFiniteDifferencesForKinematicsAndDynamicsTerms) {
  for (const Model& model : TestModels()) {
    const testing::State s = testing::RandomState(model, 80);
    const int nv = model.nv();
    for (const JacobianTermsKind kind :
         {JacobianTermsKind::kKinematics, JacobianTermsKind::kDynamics}) {
      Data d(model), work(model);
      ComputeJacobianTerms(model, s.q, s.qd, s.qdd, kind, &d);
      for (int j = 0; j < model.num_links(); ++j) {
        MatrixX J(18, 3 * nv);
        GetLinkMotionJacobian(model, d, j, JacobianVariables::kCoordinates, J);
        const Transform A0 = d.pose[j];
        auto motion = [&](const VectorX& x) {
          ComputeJacobianTerms(model, x.head(nv), x.segment(nv, nv), x.tail(nv), kind, &work);
          VectorX y(18);
          y << PoseDifference(A0, work.pose[j]), work.v[j], work.vdot[j];
          return y;
        };
        const MatrixX fd = CentralDifference(motion, Stack(s), 1e-6);
        EXPECT_LT(MaxError(J, fd), 1e-6) << model.name() << " link " << j;
      }
    }
  }
}

// The world-frame evaluation equals the paper's J_(j,k) = Xhat_k^j G_k built from App. B blocks.
TEST(LinkMotionJacobian, EqualsAppendixBBlocks) {
  for (const Model& model : TestModels()) {
    const testing::State s = testing::RandomState(model, 81);
    const int nv = model.nv();
    Data d(model);
    ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &d);
    for (int j = 0; j < model.num_links(); ++j) {
      MatrixX J(18, 3 * nv);
      GetLinkMotionJacobian(model, d, j, JacobianVariables::kTangent, J);
      for (int k = 0; k < model.num_links(); ++k) {
        const Link& L = model.link(k);
        const MatrixX block = LinkMotionJacobianBlock(model, d, j, k);
        for (int b = 0; b < 3; ++b) {
          EXPECT_LT(
              MaxError(J.middleCols(b * nv + L.idx_v, L.nv), block.middleCols(b * L.nv, L.nv)),
              1e-12)
              << model.name() << " j " << j << " k " << k;
        }
      }
    }
  }
}

TEST(TorqueJacobian, EqualsClassicalRecursionOnOneDofChains) {
  for (int seed = 1; seed <= 12; ++seed) {
    const Model model =
        seed % 2 ? MakeSerialRevoluteChain(3 + seed, seed)
                 : MakeRandomTree(3 + seed, seed, {.allow_spherical = false, .allow_fixed = true});
    const testing::State s = testing::RandomState(model, 90 + seed);
    const int nv = model.nv();
    Data d(model), dc(model);
    ClassicalDerivativesWorkspace work(model);
    ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &d);
    MatrixX cmtm(nv, 3 * nv), classical(nv, 3 * nv);
    GetTorqueJacobian(model, &d, JacobianVariables::kCoordinates, cmtm);
    ComputeTorqueJacobianClassical(model, s.q, s.qd, s.qdd, &dc, &work, classical);
    EXPECT_LT(MaxError(cmtm, classical), 1e-10) << model.name();
    Eigen::RowVectorXd row(3 * nv);
    ComputeTorqueJacobianRowClassical(model, s.q, s.qd, s.qdd, 0, &dc, &work, row);
    EXPECT_LT(MaxError(row, classical.row(0)), 1e-14);
  }
}

TEST(TorqueJacobian, ClassicalRejectsMultiDofJoints) {
  const Model model = MakeSpherical5Arm();
  const testing::State s = testing::RandomState(model, 1);
  Data d(model);
  ClassicalDerivativesWorkspace work(model);
  MatrixX out(model.nv(), 3 * model.nv());
  EXPECT_THROW(ComputeTorqueJacobianClassical(model, s.q, s.qd, s.qdd, &d, &work, out), Error);
}

// Near |q| = 0 and |q| = pi for spherical and free joints.
TEST(TorqueJacobian, SphericalSmallAndLargeRotations) {
  const Model model = MakeRandomTree(6, 3, {.free_base = true});
  for (double angle : {0.0, 1e-7, 1e-3, 3.0, 3.13}) {
    testing::State s = testing::RandomState(model, 5);
    for (const Link& L : model.links()) {
      const JointType t = TypeOf(L.joint);
      if (t != JointType::kSpherical && t != JointType::kFree) continue;
      const int r = L.idx_v + (t == JointType::kFree ? 3 : 0);
      const Vector3 dir =
          s.q.segment<3>(r).norm() > 0 ? Vector3(s.q.segment<3>(r).normalized()) : Vector3::UnitX();
      s.q.segment<3>(r) = angle * dir;
    }
    const int nv = model.nv();
    Data d(model);
    ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &d);
    MatrixX J(nv, 3 * nv);
    GetTorqueJacobian(model, &d, JacobianVariables::kCoordinates, J);
    const MatrixX ad = testing::TorqueJacobianAutoDiff(model, s.q, s.qd, s.qdd);
    EXPECT_LT(MaxError(J, ad), 1e-10) << "|q| = " << angle;
  }
}

#if MOTID_MALLOC_COUNTER_AVAILABLE
TEST(Jacobians, HotPathsDoNotAllocate) {
  const Model model = MakeHumanoid();
  const testing::State s = testing::RandomState(model, 1);
  const int nv = model.nv();
  Data d(model);
  MatrixX full(nv, 3 * nv), rows(1, 3 * nv), N(6, 3 * nv), J(18, 3 * nv);
  testing::MallocCounter counter;
  ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &d);
  GetTorqueJacobian(model, &d, JacobianVariables::kCoordinates, full);
  GetTorqueJacobianRows(model, d, 7, JacobianVariables::kCoordinates, rows);
  GetJointForceJacobian(model, d, 3, JacobianVariables::kCoordinates, N);
  GetLinkForceJacobian(model, d, 3, JacobianVariables::kCoordinates, N);
  GetLinkMotionJacobian(model, d, 12, JacobianVariables::kCoordinates, J);
  EXPECT_EQ(counter.count(), 0);
}
#endif

}  // namespace
}  // namespace motid

namespace motid {
namespace {
TEST(TorqueJacobian, TransposeProductEqualsGTimesJacobian) {
  for (const Model& model : TestModels()) {
    const testing::State s = testing::RandomState(model, 83);
    const int nv = model.nv();
    Data d(model);
    ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &d);
    const VectorX g = testing::RandomState(model, 84).qd;
    for (const JacobianVariables vars :
         {JacobianVariables::kTangent, JacobianVariables::kCoordinates}) {
      MatrixX full(nv, 3 * nv);
      GetTorqueJacobian(model, &d, vars, full);
      VectorX out(3 * nv);
      GetTorqueJacobianTransposeProduct(model, &d, g, vars, out);
      EXPECT_LT(MaxError(out.transpose(), g.transpose() * full), 1e-12) << model.name();
    }
  }
}
}  // namespace
}  // namespace motid
