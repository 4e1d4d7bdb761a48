// Identities of the 6-D operators (paper Eqs. 3-16) and the binary-operation axioms (App. A).
#include <gtest/gtest.h>

#include "motid/spatial/inertia.h"
#include "motid/spatial/motion.h"
#include "motid/spatial/skew.h"
#include "test_util.h"

namespace motid {
namespace {

using test::RandomTransform;
using test::RandomVector3;
using test::RandomVector6;

constexpr int kSeeds = 8;

TEST(Skew, CrossProductAndUnskew) {
  std::mt19937_64 rng(1);
  for (int s = 0; s < kSeeds; ++s) {
    const Vector3 a = RandomVector3(rng), b = RandomVector3(rng);
    EXPECT_LT((Skew(a) * b - a.cross(b)).norm(), 1e-15);
    EXPECT_LT((Unskew(Skew(a)) - a).norm(), 1e-15);
  }
}

TEST(Transform, InverseCompositionAndActions) {
  std::mt19937_64 rng(2);
  for (int s = 0; s < kSeeds; ++s) {
    const Transform A = RandomTransform(rng), B = RandomTransform(rng);
    const Vector6 v = RandomVector6(rng);
    EXPECT_LT((A.Matrix() * A.Inverse().Matrix() - Matrix6::Identity()).norm(), 1e-13);
    EXPECT_LT(((A * B).Matrix() - A.Matrix() * B.Matrix()).norm(), 1e-13);
    EXPECT_LT((A.Act(v) - A.Matrix() * v).norm(), 1e-13);
    EXPECT_LT((A.ActInverse(v) - A.Matrix().inverse() * v).norm(), 1e-12);
    EXPECT_LT((A.ActForce(v) - A.Matrix().inverse().transpose() * v).norm(), 1e-12);
    EXPECT_LT((A.ActInverseForce(v) - A.Matrix().transpose() * v).norm(), 1e-12);
    EXPECT_LT((A.ForceMatrix() - A.Matrix().inverse().transpose()).norm(), 1e-12);
  }
}

// Eq. 9: dA/dt = A [v.] with v = [R^T pdot; omega], along R(t) = R0 exp(t[w1 x]) exp(t^2 [w2 x]).
TEST(Transform, Eq9TimeDerivative) {
  std::mt19937_64 rng(3);
  for (int s = 0; s < kSeeds; ++s) {
    const Matrix3 R0 = ExpSO3(RandomVector3(rng));
    const Vector3 w1 = RandomVector3(rng), w2 = RandomVector3(rng);
    const Vector3 p0 = RandomVector3(rng), p1 = RandomVector3(rng), p2 = RandomVector3(rng);
    auto pose = [&](double t) {
      return Transform(R0 * ExpSO3(t * w1) * ExpSO3(t * t * w2), p0 + t * p1 + t * t * p2);
    };
    const double t = 0.3, h = 1e-5;
    const Matrix6 Adot = (pose(t + h).Matrix() - pose(t - h).Matrix()) / (2 * h);
    const Transform A = pose(t);
    const Matrix3 Rdot = (pose(t + h).R - pose(t - h).R) / (2 * h);
    Vector6 v;
    v << A.R.transpose() * (p1 + 2 * t * p2), Unskew(A.R.transpose() * Rdot);
    EXPECT_LT((Adot - A.Matrix() * MotionCross(v)).norm(), 1e-8);
  }
}

TEST(MotionCross, Eq10AdjointIdentity) {
  std::mt19937_64 rng(4);
  for (int s = 0; s < kSeeds; ++s) {
    const Transform A = RandomTransform(rng);
    const Vector6 v = RandomVector6(rng);
    const Matrix6 lhs = A.Matrix() * MotionCross(v) * A.Inverse().Matrix();
    EXPECT_LT((lhs - MotionCross(A.Act(v))).norm(), 1e-12);
  }
}

TEST(MotionCross, VectorFormsMatchMatrices) {
  std::mt19937_64 rng(5);
  for (int s = 0; s < kSeeds; ++s) {
    const Vector6 v = RandomVector6(rng), w = RandomVector6(rng), f = RandomVector6(rng);
    EXPECT_LT((MotionCross(v, w) - MotionCross(v) * w).norm(), 1e-14);
    EXPECT_LT((MotionCrossTranspose(v, f) - MotionCross(v).transpose() * f).norm(), 1e-14);
  }
}

// Eq. 16 (corrected property): [v.]^T f = [f.^] v; [f.^] is skew-symmetric.
TEST(ForceCross, Eq16Property) {
  std::mt19937_64 rng(6);
  for (int s = 0; s < kSeeds; ++s) {
    const Vector6 v = RandomVector6(rng), f = RandomVector6(rng);
    EXPECT_LT((MotionCross(v).transpose() * f - ForceCross(f) * v).norm(), 1e-14);
    EXPECT_LT((ForceCross(f) + ForceCross(f).transpose()).norm(), 1e-15);
  }
}

SpatialInertia RandomInertia(std::mt19937_64& rng) {
  const Vector3 d = RandomVector3(rng).cwiseAbs() + Vector3::Constant(0.1);
  const Matrix3 Q = ExpSO3(RandomVector3(rng));
  return SpatialInertia(
      1.0 + std::abs(RandomVector3(rng).x()), RandomVector3(rng),
      Q * Vector3(d.y() + d.z(), d.x() + d.z(), d.x() + d.y()).asDiagonal() * Q.transpose());
}

TEST(SpatialInertia, Eq11MatrixAndProducts) {
  std::mt19937_64 rng(7);
  for (int s = 0; s < kSeeds; ++s) {
    const SpatialInertia I = RandomInertia(rng);
    const Vector3 c = I.com();
    const Matrix3 cx = Skew(c);
    Matrix6 M;
    M << I.mass() * Matrix3::Identity(), I.mass() * cx.transpose(), I.mass() * cx,
        I.inertia_com() + I.mass() * cx * cx.transpose();
    EXPECT_LT((I.Matrix() - M).norm(), 1e-13);
    const Vector6 v = RandomVector6(rng);
    EXPECT_LT((I * v - M * v).norm(), 1e-13);
    const Transform A = RandomTransform(rng);
    const Matrix6 Mp = A.ForceMatrix() * M * A.Inverse().Matrix();
    EXPECT_LT((I.Transformed(A.R, A.p).Matrix() - Mp).norm(), 1e-12);
  }
}

// Eq. 13 against world-frame Newton-Euler: the body wrench f equals the rate of change of the
// world-frame spatial momentum A^-T M v, mapped back to the body frame.
TEST(RigidBodyForce, Eq13MatchesMomentumRate) {
  std::mt19937_64 rng(8);
  for (int s = 0; s < kSeeds; ++s) {
    const SpatialInertia I = RandomInertia(rng);
    const Matrix3 R0 = ExpSO3(RandomVector3(rng));
    const Vector3 w1 = RandomVector3(rng), w2 = RandomVector3(rng);
    const Vector3 p1 = RandomVector3(rng), p2 = RandomVector3(rng);
    auto motion = [&](double t, Transform* A, Vector6* v) {
      A->R = R0 * ExpSO3(t * w1) * ExpSO3(t * t * w2);
      A->p = t * p1 + t * t * p2;
      const double h = 1e-6;
      const Matrix3 Rdot = (R0 * ExpSO3((t + h) * w1) * ExpSO3((t + h) * (t + h) * w2) -
                            R0 * ExpSO3((t - h) * w1) * ExpSO3((t - h) * (t - h) * w2)) /
                           (2 * h);
      *v << A->R.transpose() * (p1 + 2 * t * p2), Unskew(A->R.transpose() * Rdot);
    };
    const double t = 0.2, h = 1e-4;
    Transform A, Ap, Am;
    Vector6 v, vp, vm;
    motion(t, &A, &v);
    motion(t + h, &Ap, &vp);
    motion(t - h, &Am, &vm);
    const Vector6 vdot = (vp - vm) / (2 * h);
    const Vector6 hdot = (Ap.ActForce(I * vp) - Am.ActForce(I * vm)) / (2 * h);
    EXPECT_LT((A.ActForce(RigidBodyForce(I, v, vdot)) - hdot).norm(),
              1e-5 * std::max(1.0, hdot.norm()));
  }
}

// Eqs. 14-15 corrected: df = M dvdot + D dv with D = -([(M v).^] + [v.]^T M).
TEST(RigidBodyForce, Eq15VariationMatrixD) {
  std::mt19937_64 rng(9);
  for (int s = 0; s < kSeeds; ++s) {
    const SpatialInertia I = RandomInertia(rng);
    const Vector6 v = RandomVector6(rng), vdot = RandomVector6(rng);
    const double h = 1e-6;
    Matrix6 Dfd, Mfd;
    for (int k = 0; k < 6; ++k) {
      const Vector6 e = Vector6::Unit(k) * h;
      Dfd.col(k) = (RigidBodyForce(I, v + e, vdot) - RigidBodyForce(I, v - e, vdot)) / (2 * h);
      Mfd.col(k) = (RigidBodyForce(I, v, vdot + e) - RigidBodyForce(I, v, vdot - e)) / (2 * h);
    }
    EXPECT_LT((MatrixD(I.Matrix(), v) - Dfd).norm(), 1e-8);
    EXPECT_LT((I.Matrix() - Mfd).norm(), 1e-8);
  }
}

// Appendix A: bilinearity (79, 80), alternativity (81), Jacobi identity (the real form of the
// garbled Eq. 82), anticommutativity (83), and the homomorphism x -> [x.] for [x x] and [v.].
TEST(BinaryOperation, AxiomsForCrossAndMotionCross) {
  std::mt19937_64 rng(10);
  for (int s = 0; s < kSeeds; ++s) {
    const Vector3 a = RandomVector3(rng), b = RandomVector3(rng), c = RandomVector3(rng);
    EXPECT_LT((a.cross(b.cross(c)) + b.cross(c.cross(a)) + c.cross(a.cross(b))).norm(), 1e-14);
    const Vector6 x1 = RandomVector6(rng), x2 = RandomVector6(rng), x3 = RandomVector6(rng);
    const double p = 0.7, q = -1.3;
    auto br = [](const Vector6& u, const Vector6& w) { return MotionCross(u, w); };
    EXPECT_LT((br(p * x1 + q * x2, x3) - p * br(x1, x3) - q * br(x2, x3)).norm(), 1e-13);
    EXPECT_LT((br(x3, p * x1 + q * x2) - p * br(x3, x1) - q * br(x3, x2)).norm(), 1e-13);
    EXPECT_LT(br(x1, x1).norm(), 1e-15);
    EXPECT_LT((br(x1, x2) + br(x2, x1)).norm(), 1e-15);
    EXPECT_LT((br(x1, br(x2, x3)) + br(x2, br(x3, x1)) + br(x3, br(x1, x2))).norm(), 1e-13);
    EXPECT_LT((MotionCross(br(x1, x2)) -
               (MotionCross(x1) * MotionCross(x2) - MotionCross(x2) * MotionCross(x1)))
                  .norm(),
              1e-13);
  }
}

}  // namespace
}  // namespace motid

namespace motid {
namespace {
TEST(SpatialInertia, StructuredProductWithMotionCross) {
  std::mt19937_64 rng(23);
  for (int s = 0; s < kSeeds; ++s) {
    const SpatialInertia I = RandomInertia(rng);
    const Vector6 x = test::RandomVector6(rng);
    EXPECT_LT((InertiaTimesMotionCross(I, x) - I.Matrix() * MotionCross(x)).norm(), 1e-13);
  }
}
}  // namespace
}  // namespace motid

namespace motid {
namespace {
// The rate of the world-frame inertia of a moving body, A^-T M A^-1 along A(t), equals the
// zero-mass inertia InertiaRate(M^w, V) for the world twist V = A v (Eq. 9: dA/dt = A [v.]).
TEST(SpatialInertia, RateIsZeroMassInertia) {
  std::mt19937_64 rng(24);
  for (int s = 0; s < kSeeds; ++s) {
    const SpatialInertia I = RandomInertia(rng);
    const Vector6 x = test::RandomVector6(rng);
    const Matrix6 dense = -(MotionCross(x).transpose() * I.Matrix() + I.Matrix() * MotionCross(x));
    const SpatialInertia rate = InertiaRate(I, x);
    EXPECT_EQ(rate.mass(), 0.0);
    EXPECT_LT((rate.Matrix() - dense).norm(), 1e-13);
    EXPECT_LT((rate * x - dense * x).norm(), 1e-13);

    const Matrix3 R0 = ExpSO3(RandomVector3(rng));
    const Vector3 w1 = RandomVector3(rng), p0 = RandomVector3(rng), p1 = RandomVector3(rng);
    auto pose = [&](double t) { return Transform(R0 * ExpSO3(t * w1), p0 + t * p1); };
    auto world = [&](double t) {
      const Transform A = pose(t);
      return I.Transformed(A.R, A.p).Matrix();
    };
    const double t = 0.4, h = 1e-5;
    const Transform A = pose(t);
    Vector6 v;  // body twist of A(t)
    v << A.R.transpose() * p1, (ExpSO3(t * w1).transpose() * w1);
    const Vector6 V = A.Act(v);
    const Matrix6 fd = (world(t + h) - world(t - h)) / (2 * h);
    EXPECT_LT((InertiaRate(I.Transformed(A.R, A.p), V).Matrix() - fd).norm(), 1e-7);
    // Rates of bodies add like inertias.
    SpatialInertia sum = I;
    sum += rate;
    EXPECT_LT((sum.Matrix() - I.Matrix() - rate.Matrix()).norm(), 1e-14);
  }
}
}  // namespace
}  // namespace motid
