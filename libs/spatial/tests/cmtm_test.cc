// Identities of the CMTM X (Eq. 17), S (Eqs. 23-25) and [dxi.] (Eqs. 26-32).
#include <gtest/gtest.h>

#include "motid/spatial/cmtm.h"
#include "motid/spatial/motion.h"
#include "test_util.h"

namespace motid {
namespace {

using test::RandomTransform;
using test::RandomVector18;
using test::RandomVector3;
using test::RandomVector6;

constexpr int kSeeds = 8;

Vector18 Stack(const Vector6& a, const Vector6& b, const Vector6& c) {
  Vector18 x;
  x << a, b, c;
  return x;
}

TEST(Cmtm, BlocksOfEq17) {
  std::mt19937_64 rng(11);
  const Transform A = RandomTransform(rng);
  const Vector6 v = RandomVector6(rng), vd = RandomVector6(rng);
  const Cmtm X = Cmtm::FromMotion(A, v, vd);
  const Matrix6 a = A.Matrix(), vx = MotionCross(v);
  EXPECT_LT((X.X1() - a).norm(), 1e-15);
  EXPECT_LT((X.X2() - a * vx).norm(), 1e-14);
  EXPECT_LT((X.X3() - 0.5 * a * (MotionCross(vd) + vx * vx)).norm(), 1e-13);
  EXPECT_LT((X.pose().Matrix() - a).norm(), 1e-14);
  EXPECT_LT((X.velocity() - v).norm(), 1e-13);
  EXPECT_LT((X.acceleration() - vd).norm(), 1e-12);
}

// Eq. 17 read as time derivatives: X2 = dA/dt, X3 = 1/2 d^2A/dt^2 along a smooth motion.
TEST(Cmtm, Eq17BlocksAreTimeDerivatives) {
  std::mt19937_64 rng(12);
  for (int s = 0; s < kSeeds; ++s) {
    const Matrix3 R0 = ExpSO3(RandomVector3(rng));
    const Vector3 w1 = RandomVector3(rng), w2 = RandomVector3(rng);
    const Vector3 p1 = RandomVector3(rng), p2 = RandomVector3(rng);
    auto pose = [&](double t) {
      return Transform(R0 * ExpSO3(t * w1) * ExpSO3(t * t * w2), t * p1 + t * t * p2);
    };
    auto twist = [&](double t) {  // body twist by differentiating R analytically via FD of A
      const double h = 1e-6;
      const Matrix6 Ad = (pose(t + h).Matrix() - pose(t - h).Matrix()) / (2 * h);
      const Matrix6 vx = pose(t).Inverse().Matrix() * Ad;
      Vector6 v;
      v << Unskew(vx.topRightCorner<3, 3>()), Unskew(vx.topLeftCorner<3, 3>());
      return v;
    };
    const double t = 0.4, h = 1e-4;
    const Vector6 v = twist(t), vd = (twist(t + h) - twist(t - h)) / (2 * h);
    const Cmtm X = Cmtm::FromMotion(pose(t), v, vd);
    const Matrix6 Ad = (pose(t + h).Matrix() - pose(t - h).Matrix()) / (2 * h);
    const Matrix6 Add =
        (pose(t + h).Matrix() - 2 * pose(t).Matrix() + pose(t - h).Matrix()) / (h * h);
    EXPECT_LT((X.X2() - Ad).norm(), 1e-6);
    EXPECT_LT((X.X3() - 0.5 * Add).norm(), 1e-5);
  }
}

TEST(Cmtm, BlockProductEqualsDenseProduct) {
  std::mt19937_64 rng(13);
  for (int s = 0; s < kSeeds; ++s) {
    const Cmtm X = Cmtm::FromMotion(RandomTransform(rng), RandomVector6(rng), RandomVector6(rng));
    const Cmtm Y = Cmtm::FromMotion(RandomTransform(rng), RandomVector6(rng), RandomVector6(rng));
    EXPECT_LT(((X * Y).Dense() - X.Dense() * Y.Dense()).norm(), 1e-11);
  }
}

// The cheap inverse X(A, v, vdot)^-1 = X(A^-1, -A v, -A vdot), and the block-wise inverse.
TEST(Cmtm, Inverse) {
  std::mt19937_64 rng(14);
  for (int s = 0; s < kSeeds; ++s) {
    const Transform A = RandomTransform(rng);
    const Vector6 v = RandomVector6(rng), vd = RandomVector6(rng);
    const Cmtm X = Cmtm::FromMotion(A, v, vd);
    const Matrix18 I = Matrix18::Identity();
    EXPECT_LT((X.Inverse().Dense() * X.Dense() - I).norm(), 1e-11);
    const Cmtm Xi = Cmtm::FromMotion(A.Inverse(), -A.Act(v), -A.Act(vd));
    EXPECT_LT((Xi.Dense() - X.Dense().inverse()).norm(), 1e-10);
  }
}

// Chain products compose motions: X(A1,v1,a1) X(A2,v2,a2) encodes Eqs. 44, 46, 48.
TEST(Cmtm, ProductEncodesEqs44To48) {
  std::mt19937_64 rng(15);
  for (int s = 0; s < kSeeds; ++s) {
    const Transform Ai = RandomTransform(rng), Aji = RandomTransform(rng);
    const Vector6 vi = RandomVector6(rng), ai = RandomVector6(rng);
    const Vector6 vji = RandomVector6(rng), aji = RandomVector6(rng);
    const Cmtm Xj = Cmtm::FromMotion(Ai, vi, ai) * Cmtm::FromMotion(Aji, vji, aji);
    const Vector6 x = Aji.ActInverse(vi);
    EXPECT_LT((Xj.pose().Matrix() - (Ai * Aji).Matrix()).norm(), 1e-12);
    EXPECT_LT((Xj.velocity() - (vji + x)).norm(), 1e-11);
    EXPECT_LT((Xj.acceleration() - (aji + Aji.ActInverse(ai) + MotionCross(x, vji))).norm(), 1e-10);
  }
}

TEST(MatrixS, InverseOfEq25) {
  std::mt19937_64 rng(16);
  for (int s = 0; s < kSeeds; ++s) {
    const Vector6 v = RandomVector6(rng), vd = RandomVector6(rng);
    EXPECT_LT((MatrixS(v, vd) * MatrixSInverse(v, vd) - Matrix18::Identity()).norm(), 1e-13);
  }
}

// Eqs. 21-23: S dx equals [dalpha; dzeta; deta] computed from their definitions.
TEST(MatrixS, Eq23MatchesDefinitions) {
  std::mt19937_64 rng(17);
  const Vector6 v = RandomVector6(rng), vd = RandomVector6(rng);
  const Vector6 da = RandomVector6(rng), dv = RandomVector6(rng), dvd = RandomVector6(rng);
  const Vector6 dz = dv + MotionCross(da, v);
  const Vector6 de = 0.5 * (dvd + MotionCross(da, vd) + MotionCross(dz, v));
  EXPECT_LT((MatrixS(v, vd) * Stack(da, dv, dvd) - Stack(da, dz, de)).norm(), 1e-13);
}

// Eq. 28: dX = X [dxi.] with dxi = S dx, by central differences along
// A -> A A(e dp, exp(e dphi)), v -> v + e dv, vdot -> vdot + e dvdot.
TEST(Cmtm, Eq28Variation) {
  std::mt19937_64 rng(18);
  for (int s = 0; s < kSeeds; ++s) {
    const Transform A = RandomTransform(rng);
    const Vector6 v = RandomVector6(rng), vd = RandomVector6(rng);
    const Vector6 da = RandomVector6(rng), dv = RandomVector6(rng), dvd = RandomVector6(rng);
    auto X = [&](double e) {
      const Transform Ae = A * Transform(ExpSO3(e * da.tail<3>()), e * da.head<3>());
      return Cmtm::FromMotion(Ae, v + e * dv, vd + e * dvd).Dense();
    };
    const double h = 1e-6;
    const Matrix18 dX = (X(h) - X(-h)) / (2 * h);
    const Vector18 dxi = MatrixS(v, vd) * Stack(da, dv, dvd);
    EXPECT_LT((dX - X(0) * XiCross(dxi)).norm() / dX.norm(), 1e-8);
  }
}

// Eq. 32 (corrected): X [dxi.] X^-1 = [(X dxi).].
TEST(Cmtm, Eq32Adjoint) {
  std::mt19937_64 rng(19);
  for (int s = 0; s < kSeeds; ++s) {
    const Cmtm X = Cmtm::FromMotion(RandomTransform(rng), RandomVector6(rng), RandomVector6(rng));
    const Vector18 dxi = RandomVector18(rng);
    const Matrix18 lhs = X.Dense() * XiCross(dxi) * X.Inverse().Dense();
    EXPECT_LT((lhs - XiCross(X.Dense() * dxi)).norm() / lhs.norm(), 1e-12);
  }
}

// Appendix A for the 18-D operator: bilinearity, alternativity, anticommutativity, Jacobi, and
// the homomorphism [(x1.x2).] = [x1.][x2.] - [x2.][x1.].
TEST(XiCross, BinaryOperationAxioms) {
  std::mt19937_64 rng(20);
  for (int s = 0; s < kSeeds; ++s) {
    const Vector18 x1 = RandomVector18(rng), x2 = RandomVector18(rng), x3 = RandomVector18(rng);
    auto br = [](const Vector18& a, const Vector18& b) -> Vector18 { return XiCross(a) * b; };
    const double p = 0.3, q = 2.1;
    EXPECT_LT((br(p * x1 + q * x2, x3) - p * br(x1, x3) - q * br(x2, x3)).norm(), 1e-12);
    EXPECT_LT((br(x3, p * x1 + q * x2) - p * br(x3, x1) - q * br(x3, x2)).norm(), 1e-12);
    EXPECT_LT(br(x1, x1).norm(), 1e-14);
    EXPECT_LT((br(x1, x2) + br(x2, x1)).norm(), 1e-14);
    EXPECT_LT((br(x1, br(x2, x3)) + br(x2, br(x3, x1)) + br(x3, br(x1, x2))).norm(), 1e-12);
    EXPECT_LT(
        (XiCross(br(x1, x2)) - (XiCross(x1) * XiCross(x2) - XiCross(x2) * XiCross(x1))).norm(),
        1e-12);
  }
}

}  // namespace
}  // namespace motid
