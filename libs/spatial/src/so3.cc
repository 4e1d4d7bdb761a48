#include "motid/spatial/so3.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "motid/spatial/skew.h"
#include "motid/spatial/so3_kernels.h"

namespace motid {

namespace {

using internal::ClosedForm;
using internal::EvaluateSeries;
using internal::FirstOrder;
using internal::FirstOrderSeries;
using internal::kD1;
using internal::kD2;
using internal::Rates;
using internal::Rotation;

// d1, d2 for t >= 1.
void SecondOrder(const ClosedForm& f, double* d1, double* d2) {
  const double t = f.t, t2 = t * t, i2 = f.inv_t * f.inv_t, i6 = i2 * i2 * i2;
  *d1 = (t2 * f.c - 5.0 * t * f.s + 8.0 - 8.0 * f.c) * i6;
  *d2 = (8.0 * t + 7.0 * t * f.c + t2 * f.s - 15.0 * f.s) * i6 * f.inv_t;
}

So3Coefficients AllCoefficients(double t2, So3FirstOrder* first) {
  So3Coefficients k;
  if (t2 >= 1.0) {
    const ClosedForm f(t2);
    *first = FirstOrder(f);
    SecondOrder(f, &k.d1, &k.d2);
  } else {
    *first = FirstOrderSeries(t2);
    k.d1 = EvaluateSeries(kD1, t2);
    k.d2 = EvaluateSeries(kD2, t2);
  }
  k.a = first->a;
  k.b = first->b;
  k.c1 = first->c1;
  k.c2 = first->c2;
  return k;
}

}  // namespace

So3Coefficients ComputeSo3Coefficients(double t) {
  So3FirstOrder first;
  return AllCoefficients(t * t, &first);
}

So3FirstOrder ComputeSo3FirstOrder(double t2) { return internal::So3FirstOrderOf(t2); }

void ComputeSo3Motion(const Vector3& q, const Vector3& qd, const Vector3& qdd, Matrix3* R,
                      Vector3* psi, Vector3* psidot) {
  const double t2 = q.squaredNorm();
  const So3FirstOrder k = ComputeSo3FirstOrder(t2);
  if (R) Rotation(k, q, t2, R);
  Rates(k, q, qd, qdd, psi, psidot);
}

Matrix3 ExpSO3(const Vector3& q) {
  const double t2 = q.squaredNorm();
  Matrix3 R;
  Rotation(ComputeSo3FirstOrder(t2), q, t2, &R);
  return R;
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
  const So3FirstOrder k = ComputeSo3FirstOrder(q.squaredNorm());
  const Matrix3 qx = Skew(q);
  return Matrix3::Identity() - k.a * qx + k.b * qx * qx;
}

namespace {

// J_r and Jdot(q, qd) as matrices, with [q x]^2 = q q^T - |q|^2 I and
// [qd x][q x] + [q x][qd x] = q qd^T + qd q^T - 2 (q . qd) I.
void RightJacobianAndRate(const So3FirstOrder& k, const Vector3& q, const Vector3& qd, Matrix3* Jr,
                          Matrix3* Jdot) {
  const double t2 = q.squaredNorm();
  const double s = q.dot(qd);
  const Matrix3 qqT = q * q.transpose();
  *Jr = k.b * qqT - k.a * Skew(q);
  Jr->diagonal().array() += 1.0 - k.b * t2;
  *Jdot = (k.c2 * s) * qqT + k.b * (q * qd.transpose() + qd * q.transpose()) -
          (k.c1 * s) * Skew(q) - k.a * Skew(qd);
  Jdot->diagonal().array() -= k.c2 * s * t2 + 2.0 * k.b * s;
}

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

void Derivatives(const So3Coefficients& k, const So3FirstOrder& first, const Vector3& q,
                 const Vector3& qd, const Vector3& qdd, So3Derivatives* d) {
  RightJacobianAndRate(first, q, qd, &d->Jr, &d->Jdot);
  d->W_qd = ComputeW(k, q, qd);
  d->W_qdd = ComputeW(k, q, qdd);
  d->Z_qd = ComputeZ(k, q, qd);
}

}  // namespace

void ComputeRightJacobianAndRate(const Vector3& q, const Vector3& qd, Matrix3* Jr, Matrix3* Jdot) {
  RightJacobianAndRate(ComputeSo3FirstOrder(q.squaredNorm()), q, qd, Jr, Jdot);
}

So3Derivatives ComputeSo3Derivatives(const Vector3& q, const Vector3& qd, const Vector3& qdd) {
  So3Derivatives d;
  ComputeSo3MotionAndDerivatives(q, qd, qdd, nullptr, nullptr, nullptr, &d);
  return d;
}

void ComputeSo3MotionAndDerivatives(const Vector3& q, const Vector3& qd, const Vector3& qdd,
                                    Matrix3* R, Vector3* psi, Vector3* psidot,
                                    So3Derivatives* derivatives) {
  const double t2 = q.squaredNorm();
  So3FirstOrder first;
  const So3Coefficients k = AllCoefficients(t2, &first);
  if (R) Rotation(first, q, t2, R);
  Rates(first, q, qd, qdd, psi, psidot);
  if (derivatives) Derivatives(k, first, q, qd, qdd, derivatives);
}

}  // namespace motid
