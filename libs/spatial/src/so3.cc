#include "motid/spatial/so3.h"

#include <algorithm>
#include <cmath>

#include "motid/spatial/skew.h"

namespace motid {

namespace {
constexpr int kSeriesTerms = 14;  // enough for double precision for t < 1 (docs/errata.md)
}  // namespace

So3Coefficients ComputeSo3Coefficients(double t) {
  So3Coefficients k{};
  if (t >= 1.0) {
    const double s = std::sin(t), c = std::cos(t);
    const double t2 = t * t, t3 = t2 * t, t4 = t2 * t2;
    k.a = (1.0 - c) / t2;
    k.b = (t - s) / t3;
    k.c1 = (t * s - 2.0 * (1.0 - c)) / t4;
    k.c2 = (3.0 * s - 2.0 * t - t * c) / (t4 * t);
    k.d1 = (t2 * c - 5.0 * t * s + 8.0 - 8.0 * c) / (t4 * t2);
    k.d2 = (8.0 * t + 7.0 * t * c + t2 * s - 15.0 * s) / (t4 * t3);
    return k;
  }
  // Series in x = t^2: a = sum (-1)^n x^n/(2n+2)!, b = sum (-1)^n x^n/(2n+3)!, and the derivative
  // series c = sum 2n (-1)^n x^(n-1)/(...)!, d = sum 2n(2n-2) (-1)^n x^(n-2)/(...)!.
  const double x = t * t;
  double pw[kSeriesTerms];  // x^n
  pw[0] = 1.0;
  for (int n = 1; n < kSeriesTerms; ++n) pw[n] = pw[n - 1] * x;
  double fa = 0.5, fb = 1.0 / 6.0;  // 1/(2n+2)!, 1/(2n+3)!
  double sign = 1.0;
  k.a = k.b = k.c1 = k.c2 = k.d1 = k.d2 = 0.0;
  for (int n = 0; n < kSeriesTerms; ++n) {
    k.a += sign * pw[n] * fa;
    k.b += sign * pw[n] * fb;
    if (n >= 1) {
      k.c1 += sign * 2.0 * n * pw[n - 1] * fa;
      k.c2 += sign * 2.0 * n * pw[n - 1] * fb;
    }
    if (n >= 2) {
      const double w = 2.0 * n * (2.0 * n - 2.0);
      k.d1 += sign * w * pw[n - 2] * fa;
      k.d2 += sign * w * pw[n - 2] * fb;
    }
    fa /= (2.0 * n + 3.0) * (2.0 * n + 4.0);
    fb /= (2.0 * n + 4.0) * (2.0 * n + 5.0);
    sign = -sign;
  }
  return k;
}

Matrix3 ExpSO3(const Vector3& q) {
  const double t2 = q.squaredNorm();
  const double t = std::sqrt(t2);
  double sinc, cosc;  // sin(t)/t, (1-cos t)/t^2
  if (t < 1e-3) {
    sinc = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
    cosc = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
  } else {
    sinc = std::sin(t) / t;
    cosc = (1.0 - std::cos(t)) / t2;
  }
  const Matrix3 qx = Skew(q);
  return Matrix3::Identity() + sinc * qx + cosc * qx * qx;
}

Vector3 LogSO3(const Matrix3& R) {
  const double c = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);
  const Vector3 w(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // 2 sin(t) n
  const double s = 0.5 * w.norm();
  const double t = std::atan2(s, c);
  if (c > -0.99) {
    // t / (2 sin t), with its series near zero
    const double f = (t < 1e-4) ? 0.5 * (1.0 + t * t / 6.0) : 0.5 * t / s;
    return f * w;
  }
  // Near pi: n n^T = (sym(R) - c I) / (1 - c).
  const Matrix3 B = (0.5 * (R + R.transpose()) - c * Matrix3::Identity()) / (1.0 - c);
  int i = 0;
  B.diagonal().maxCoeff(&i);
  Vector3 n = B.col(i) / std::sqrt(std::max(B(i, i), 1e-300));
  n.normalize();
  if (n.dot(w) < 0.0) n = -n;
  return t * n;
}

Matrix3 RightJacobianSO3(const Vector3& q) {
  const So3Coefficients k = ComputeSo3Coefficients(q.norm());
  const Matrix3 qx = Skew(q);
  return Matrix3::Identity() - k.a * qx + k.b * qx * qx;
}

void ComputeRightJacobianAndRate(const Vector3& q, const Vector3& qd, Matrix3* Jr, Matrix3* Jdot) {
  const So3Coefficients k = ComputeSo3Coefficients(q.norm());
  const Matrix3 qx = Skew(q);
  const Matrix3 qdx = Skew(qd);
  const Matrix3 qx2 = qx * qx;
  const double s = q.dot(qd);
  *Jr = Matrix3::Identity() - k.a * qx + k.b * qx2;
  *Jdot = -k.c1 * s * qx - k.a * qdx + k.c2 * s * qx2 + k.b * (qdx * qx + qx * qdx);
}

namespace {

// W(q, u) = d(J_r(q) u)/dq.
Matrix3 ComputeW(const So3Coefficients& k, const Vector3& q, const Vector3& u) {
  const double s = q.dot(u);
  const Vector3 qxu = q.cross(u);
  const Vector3 qxqxu = q.cross(qxu);
  return k.a * Skew(u) - k.c1 * qxu * q.transpose() + k.c2 * qxqxu * q.transpose() +
         k.b * (s * Matrix3::Identity() + q * u.transpose() - 2.0 * u * q.transpose());
}

// Z(q, u) = d(Jdot(q, u) u)/dq with u fixed.
Matrix3 ComputeZ(const So3Coefficients& k, const Vector3& q, const Vector3& u) {
  const double s = q.dot(u);
  const double uu = u.squaredNorm();
  const Vector3 qxu = q.cross(u);
  const Vector3 qxqxu = q.cross(qxu);
  const Matrix3 I = Matrix3::Identity();
  return -qxu * (s * k.d1 * q + k.c1 * u).transpose() + k.c1 * s * Skew(u) +
         qxqxu * (s * k.d2 * q + k.c2 * u).transpose() +
         k.c2 * s * (s * I + q * u.transpose() - 2.0 * u * q.transpose()) +
         k.c2 * (uu * q - s * u) * q.transpose() + k.b * (uu * I - u * u.transpose());
}

}  // namespace

So3Derivatives ComputeSo3Derivatives(const Vector3& q, const Vector3& qd, const Vector3& qdd) {
  const So3Coefficients k = ComputeSo3Coefficients(q.norm());
  const Matrix3 qx = Skew(q);
  const Matrix3 qdx = Skew(qd);
  const Matrix3 qx2 = qx * qx;
  const double s = q.dot(qd);
  So3Derivatives d;
  d.Jr = Matrix3::Identity() - k.a * qx + k.b * qx2;
  d.Jdot = -k.c1 * s * qx - k.a * qdx + k.c2 * s * qx2 + k.b * (qdx * qx + qx * qdx);
  d.W_qd = ComputeW(k, q, qd);
  d.W_qdd = ComputeW(k, q, qdd);
  d.Z_qd = ComputeZ(k, q, qd);
  return d;
}

}  // namespace motid
