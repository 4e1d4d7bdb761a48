// Joint coordinate maps (Eqs. 36-37): theta, psi, psidot against finite differences, and the map Q.
#include <gtest/gtest.h>

#include <random>

#include "motid/model/joint.h"
#include "motid/spatial/skew.h"
#include "motid/spatial/so3.h"
#include "motid/testing/finite_difference.h"

namespace motid {
namespace {

using testing::CentralDifference;
using testing::MaxError;

std::vector<Joint> AllJoints() {
  return {RevoluteJoint{Vector3(1, 2, 3).normalized()},
          PrismaticJoint{Vector3(-1, 0, 1).normalized()}, SphericalJoint{}, FreeJoint{}};
}

// Coordinates at which maps are tested: random, at 0, small angles, near |q| = pi.
std::vector<VectorX> TestCoordinates(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<VectorX> out;
  for (double scale : {0.0, 1e-7, 0.5, 2.0, 3.1}) {
    VectorX q(n);
    for (int i = 0; i < n; ++i) q[i] = g(rng);
    if (n >= 3) q.tail<3>() = q.tail<3>().normalized() * scale;  // rotation vector
    out.push_back(q);
  }
  return out;
}

// Body-frame variation of the joint transform: vee(A^-1 dA) for q -> q + h e_k.
VectorX TangentOf(const Joint& j, const VectorX& q0, const VectorX& q) {
  const Transform A0 = JointTransform(j, q0.data());
  const Transform A = JointTransform(j, q.data());
  const Transform D = A0.Inverse() * A;
  Vector6 x;
  x << D.p, LogSO3(D.R);
  return x;
}

TEST(JointMaps, ThetaPsiPsidotAgainstFiniteDifferences) {
  std::mt19937_64 rng(31);
  std::normal_distribution<double> g(0.0, 1.0);
  for (const Joint& joint : AllJoints()) {
    const int n = JointDof(joint);
    const MotionSubspace K = JointMotionSubspace(joint);
    for (const VectorX& q : TestCoordinates(n, rng)) {
      VectorX qd(n), qdd(n);
      for (int i = 0; i < n; ++i) qd[i] = g(rng), qdd[i] = g(rng);
      VectorX psi(n), psidot(n);
      ComputeJointVelocity(joint, q.data(), qd.data(), qdd.data(), psi.data(), psidot.data());
      CoordinateMap Q;
      ComputeCoordinateMap(joint, q.data(), qd.data(), qdd.data(), &Q);

      // dtheta/dq: K dtheta = vee(A^-1 dA) (Eq. 36)
      const MatrixX dalpha_dq =
          CentralDifference([&](const VectorX& x) { return TangentOf(joint, q, x); }, q, 1e-6);
      EXPECT_LT(MaxError(K * Q.topLeftCorner(n, n), dalpha_dq), 1e-8)
          << JointTypeName(TypeOf(joint));

      // psi = K^T vee(A^-1 dA/dt) along q(t) = q + t qd + t^2/2 qdd (Eq. 37), and psidot its rate
      auto psi_at = [&](double t) {
        const VectorX qt = q + t * qd + 0.5 * t * t * qdd;
        const VectorX qdt = qd + t * qdd;
        VectorX p(n), pd(n);
        ComputeJointVelocity(joint, qt.data(), qdt.data(), qdd.data(), p.data(), pd.data());
        return p;
      };
      const double h = 1e-6;
      const VectorX twist_fd = (TangentOf(joint, q, q + h * qd + 0.5 * h * h * qdd) -
                                TangentOf(joint, q, q - h * qd + 0.5 * h * h * qdd)) /
                               (2 * h);
      EXPECT_LT(MaxError(K * psi, twist_fd), 1e-8) << JointTypeName(TypeOf(joint));
      EXPECT_LT(MaxError(psidot, (psi_at(h) - psi_at(-h)) / (2 * h)), 1e-7)
          << JointTypeName(TypeOf(joint));

      // Q rows for psi and psidot against finite differences in (q, qd, qdd)
      VectorX x(3 * n);
      x << q, qd, qdd;
      auto maps = [&](const VectorX& y) {
        VectorX p(n), pd(n), out(2 * n);
        ComputeJointVelocity(joint, y.data(), y.data() + n, y.data() + 2 * n, p.data(), pd.data());
        out << p, pd;
        return out;
      };
      const MatrixX fd = CentralDifference(maps, x, 1e-6);
      EXPECT_LT(MaxError(Q.bottomRows(2 * n), fd), 1e-8)
          << JointTypeName(TypeOf(joint)) << " |q| = " << q.norm();
    }
  }
}

TEST(JointMaps, SphericalMapAtZero) {
  const Vector3 qd(0.3, -0.2, 0.9), qdd(1.0, 0.5, -0.4);
  CoordinateMap Q;
  const Vector3 q = Vector3::Zero();
  ComputeCoordinateMap(SphericalJoint{}, q.data(), qd.data(), qdd.data(), &Q);
  const Matrix3 qdx = Skew(qd), qddx = Skew(qdd);
  EXPECT_LT((Q.block<3, 3>(0, 0) - Matrix3::Identity()).norm(), 1e-15);
  EXPECT_LT((Q.block<3, 3>(3, 0) - 0.5 * qdx).norm(), 1e-15);
  EXPECT_LT((Q.block<3, 3>(6, 0) - (0.5 * qddx - qdx * qdx / 6.0)).norm(), 1e-15);
  EXPECT_LT((Q.block<3, 3>(6, 3)).norm(), 1e-15);
}

TEST(JointMaps, SubspaceShapes) {
  EXPECT_EQ(JointMotionSubspace(FixedJoint{}).cols(), 0);
  EXPECT_EQ(JointMotionSubspace(SphericalJoint{}).cols(), 3);
  EXPECT_EQ(JointMotionSubspace(FreeJoint{}).cols(), 6);
  const MotionSubspace K = JointMotionSubspace(RevoluteJoint{Vector3::UnitZ()});
  EXPECT_EQ(K.col(0), Vector6::Unit(5));
}

}  // namespace
}  // namespace motid
