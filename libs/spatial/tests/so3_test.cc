// Rotation-vector maps: exp/log, the right Jacobian and its derivatives, and the series near 0.
#include <gtest/gtest.h>

#include <cmath>

#include "motid/spatial/skew.h"
#include "motid/spatial/so3.h"
#include "test_util.h"

namespace motid {
namespace {

using test::RandomVector3;

std::vector<Vector3> TestPoints() {
  std::mt19937_64 rng(21);
  std::vector<Vector3> pts = {Vector3::Zero(), Vector3(1e-9, 0, 0), Vector3(0, 1e-7, 2e-7)};
  for (double t : {1e-3, 0.01, 0.3, 0.99, 1.0, 1.01, 2.0, 3.0, 3.1}) {
    pts.push_back(RandomVector3(rng).normalized() * t);
  }
  return pts;
}

TEST(So3, ExpLogRoundTrip) {
  for (const Vector3& q : TestPoints()) {
    const Matrix3 R = ExpSO3(q);
    EXPECT_LT((R.transpose() * R - Matrix3::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    EXPECT_LT((LogSO3(R) - q).norm(), 1e-9 * std::max(1.0, 1.0 / (M_PI - q.norm())));
  }
  // exactly pi
  const Vector3 q = Vector3(1, 2, 2).normalized() * M_PI;
  const Vector3 r = LogSO3(ExpSO3(q));
  EXPECT_LT((ExpSO3(r) - ExpSO3(q)).norm(), 1e-12);
  EXPECT_NEAR(r.norm(), M_PI, 1e-9);
}

TEST(So3, SeriesAgreeWithClosedFormsAndAreContinuous) {
  // Closed forms are accurate near t = 1 (docs/errata.md table); the series is used below 1.
  for (double t : {0.5, 0.9, 0.999999}) {
    const So3Coefficients k = ComputeSo3Coefficients(t);
    const double s = std::sin(t), c = std::cos(t), t2 = t * t;
    EXPECT_NEAR(k.a, (1 - c) / t2, 1e-15);
    EXPECT_NEAR(k.b, (t - s) / (t2 * t), 1e-15);
    EXPECT_NEAR(k.c1, (t * s - 2 * (1 - c)) / (t2 * t2), 1e-12);
    EXPECT_NEAR(k.c2, (3 * s - 2 * t - t * c) / (t2 * t2 * t), 1e-12);
    EXPECT_NEAR(k.d1, (t2 * c - 5 * t * s + 8 - 8 * c) / (t2 * t2 * t2), 1e-10);
    EXPECT_NEAR(k.d2, (8 * t + 7 * t * c + t2 * s - 15 * s) / (t2 * t2 * t2 * t), 1e-9);
  }
  const So3Coefficients z = ComputeSo3Coefficients(0.0);
  EXPECT_DOUBLE_EQ(z.a, 0.5);
  EXPECT_DOUBLE_EQ(z.b, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(z.c1, -1.0 / 12.0);
  EXPECT_DOUBLE_EQ(z.c2, -1.0 / 60.0);
  EXPECT_DOUBLE_EQ(z.d1, 1.0 / 90.0);
  EXPECT_DOUBLE_EQ(z.d2, 1.0 / 630.0);
  const So3Coefficients lo = ComputeSo3Coefficients(1.0 - 1e-12), hi = ComputeSo3Coefficients(1.0);
  EXPECT_NEAR(lo.d2, hi.d2, 1e-12);
  EXPECT_NEAR(lo.c2, hi.c2, 1e-13);
}

// R(q + dq) = R(q) exp([J_r dq x]).
TEST(So3, RightJacobianByFiniteDifferences) {
  for (const Vector3& q : TestPoints()) {
    const Matrix3 Jr = RightJacobianSO3(q);
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      const Vector3 e = Vector3::Unit(k) * h;
      const Matrix3 dR = ExpSO3(q).transpose() * (ExpSO3(q + e) - ExpSO3(q - e)) / (2 * h);
      EXPECT_LT((Unskew(dR) - Jr.col(k)).norm(), 1e-8) << "q = " << q.transpose();
    }
  }
}

TEST(So3, DerivativesByFiniteDifferences) {
  std::mt19937_64 rng(22);
  for (const Vector3& q : TestPoints()) {
    const Vector3 qd = RandomVector3(rng), qdd = RandomVector3(rng);
    const So3Derivatives d = ComputeSo3Derivatives(q, qd, qdd);
    const double h = 1e-6;
    Matrix3 W_fd, Z_fd, Jdot_fd = Matrix3::Zero();
    auto jdot_u = [&](const Vector3& x) {
      Matrix3 Jr, Jd;
      ComputeRightJacobianAndRate(x, qd, &Jr, &Jd);
      return Vector3(Jd * qd);
    };
    for (int k = 0; k < 3; ++k) {
      const Vector3 e = Vector3::Unit(k) * h;
      W_fd.col(k) = (RightJacobianSO3(q + e) * qd - RightJacobianSO3(q - e) * qd) / (2 * h);
      Z_fd.col(k) = (jdot_u(q + e) - jdot_u(q - e)) / (2 * h);
      Jdot_fd += (RightJacobianSO3(q + e) - RightJacobianSO3(q - e)) / (2 * h) * qd[k];
    }
    EXPECT_LT((d.W_qd - W_fd).norm(), 1e-8) << q.transpose();
    EXPECT_LT((d.Z_qd - Z_fd).norm(), 1e-8) << q.transpose();
    EXPECT_LT((d.Jdot - Jdot_fd).norm(), 1e-8) << q.transpose();
    // Jdot_r qd is a quadratic form: W(q, u) w = Jdot(q, w) u.
    Matrix3 Jr, Jd_qdd;
    ComputeRightJacobianAndRate(q, qdd, &Jr, &Jd_qdd);
    EXPECT_LT((d.W_qd * qdd - Jd_qdd * qd).norm(), 1e-12);
  }
}

TEST(So3, LimitsAtZero) {
  const Vector3 u(0.3, -1.2, 0.8);
  const So3Derivatives d = ComputeSo3Derivatives(Vector3::Zero(), u, u);
  EXPECT_LT((d.W_qd - 0.5 * Skew(u)).norm(), 1e-15);
  EXPECT_LT((d.Jdot + 0.5 * Skew(u)).norm(), 1e-15);
  EXPECT_LT((d.Z_qd + Skew(u) * Skew(u) / 6.0).norm(), 1e-15);
}

}  // namespace
}  // namespace motid

namespace motid {
namespace {

// Rotation vectors of the lengths 0, 1e-7, 0.5, 2 and 3.1 rad (series and closed forms).
std::vector<Vector3> LengthPoints() {
  std::mt19937_64 rng(23);
  std::vector<Vector3> pts;
  for (double t : {0.0, 1e-7, 0.5, 2.0, 3.1})
    pts.push_back(test::RandomVector3(rng).normalized() * t);
  return pts;
}

TEST(So3, FirstOrderCoefficientsMatchClosedForms) {
  for (double t : {1e-7, 0.5, 0.999, 1.0, 2.0, 3.1}) {
    const So3FirstOrder k = ComputeSo3FirstOrder(t * t);
    const So3Coefficients all = ComputeSo3Coefficients(t);
    const double s = std::sin(t), c = std::cos(t), t2 = t * t;
    EXPECT_NEAR(k.s, s / t, 1e-15);
    EXPECT_NEAR(k.a, t < 1e-3 ? 0.5 - t2 / 24 : (1 - c) / t2, 1e-15);
    EXPECT_NEAR(k.b, t < 1e-3 ? 1.0 / 6 - t2 / 120 : (t - s) / (t2 * t), 1e-14);
    EXPECT_EQ(k.a, all.a);
    EXPECT_EQ(k.b, all.b);
    EXPECT_EQ(k.c1, all.c1);
    EXPECT_EQ(k.c2, all.c2);
  }
}

// R = exp([q x]) against Rodrigues' formula, psi = J_r qd and psidot = J_r qdd + Jdot qd against
// the matrix forms and against central differences of the rotation along a path.
TEST(So3, MotionMatchesMatrixFormsAndFiniteDifferences) {
  std::mt19937_64 rng(24);
  for (const Vector3& q : LengthPoints()) {
    const Vector3 qd = test::RandomVector3(rng), qdd = test::RandomVector3(rng);
    Matrix3 R;
    Vector3 psi, psidot;
    ComputeSo3Motion(q, qd, qdd, &R, &psi, &psidot);
    const double t = q.norm();
    const Vector3 n = t > 0 ? Vector3(q / t) : Vector3::UnitX();
    const Matrix3 rodrigues =
        Matrix3::Identity() + std::sin(t) * Skew(n) + (1 - std::cos(t)) * Skew(n) * Skew(n);
    EXPECT_LT((R - rodrigues).norm(), 1e-15) << t;
    Matrix3 Jr, Jdot;
    ComputeRightJacobianAndRate(q, qd, &Jr, &Jdot);
    EXPECT_LT((psi - Jr * qd).norm(), 1e-14) << t;
    EXPECT_LT((psidot - Jr * qdd - Jdot * qd).norm(), 1e-14) << t;
    // The same from the combined call, with the derivatives of ComputeSo3Derivatives.
    Matrix3 R2;
    Vector3 psi2, psidot2;
    So3Derivatives d;
    ComputeSo3MotionAndDerivatives(q, qd, qdd, &R2, &psi2, &psidot2, &d);
    EXPECT_EQ(R, R2);
    EXPECT_EQ(psi, psi2);
    EXPECT_EQ(psidot, psidot2);
    const So3Derivatives ref = ComputeSo3Derivatives(q, qd, qdd);
    EXPECT_EQ(d.W_qd, ref.W_qd);
    EXPECT_EQ(d.Z_qd, ref.Z_qd);
    // Along q(h) = q + h qd + h^2/2 qdd: [psi x] = R^T dR/dh, psi(h) has the rate psidot.
    const double h = 1e-5;
    const auto path = [&](double s) { return Vector3(q + s * qd + 0.5 * s * s * qdd); };
    const Matrix3 dR = (ExpSO3(path(h)) - ExpSO3(path(-h))) / (2 * h);
    EXPECT_LT((Unskew(R.transpose() * dR) - psi).norm(), 1e-8) << t;
    Vector3 psi_p, psi_m;
    ComputeSo3Motion(path(h), qd + h * qdd, qdd, nullptr, &psi_p, nullptr);
    ComputeSo3Motion(path(-h), qd - h * qdd, qdd, nullptr, &psi_m, nullptr);
    EXPECT_LT(((psi_p - psi_m) / (2 * h) - psidot).norm(), 1e-7) << t;
  }
}

}  // namespace
}  // namespace motid
