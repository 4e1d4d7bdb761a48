// Inline kernels of the rotation-vector maps (so3.h), for the forward recursions that evaluate
// them once per joint and sample; not API.
#pragma once

#include <array>
#include <cmath>

#include "motid/spatial/so3.h"

namespace motid::internal {

// Below t = 1 the coefficients are power series in x = t^2 (docs/errata.md), evaluated by
// Estrin's scheme (EvaluateSeries) with the coefficients below; 10 terms leave a truncation error
// under 1e-19 for every series at x < 1 (the largest first omitted term is that of sin(t)/t,
// 1/21!).
inline constexpr int kSeriesTerms = 10;
using Series = std::array<double, kSeriesTerms>;

// (-1)^n / (2n + offset)!, times the n-th derivative factor of the series' order:
// order 0: x^n, order 1: 2n x^(n-1) (d/dt / t), order 2: 2n (2n-2) x^(n-2).
constexpr Series MakeSeries(int offset, int order) {
  Series c{};
  for (int m = 0; m < kSeriesTerms; ++m) {
    const int n = m + order;  // the power-series index that lands on x^m
    double f = 1.0;
    for (int k = 2; k <= 2 * n + offset; ++k) f *= k;
    double w = 1.0;
    if (order >= 1) w *= 2.0 * n;
    if (order >= 2) w *= 2.0 * n - 2.0;
    c[m] = ((n % 2) ? -w : w) / f;
  }
  return c;
}

inline constexpr Series kSinc = MakeSeries(1, 0);  // sin(t)/t
inline constexpr Series kA = MakeSeries(2, 0);     // (1 - cos t)/t^2
inline constexpr Series kB = MakeSeries(3, 0);     // (t - sin t)/t^3
inline constexpr Series kC1 = MakeSeries(2, 1);
inline constexpr Series kC2 = MakeSeries(3, 1);
inline constexpr Series kD1 = MakeSeries(2, 2);
inline constexpr Series kD2 = MakeSeries(3, 2);

// The series at x by Estrin's scheme (pairs c_m + c_(m+1) x combined with x^2, x^4, x^8): the
// same terms as Horner's rule with a dependency chain of four steps instead of ten.
static_assert(kSeriesTerms == 10, "Estrin's scheme below is written for 10 terms");
inline double EvaluateSeries(const Series& c, double x) {
  const double x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
  const double p01 = c[0] + c[1] * x, p23 = c[2] + c[3] * x, p45 = c[4] + c[5] * x,
               p67 = c[6] + c[7] * x, p89 = c[8] + c[9] * x;
  return (p01 + x2 * p23) + x4 * (p45 + x2 * p67) + x8 * p89;
}

// The closed forms from one sin/cos pair (t >= 1).
struct ClosedForm {
  double t, inv_t, s, c;
  explicit ClosedForm(double t2)
      : t(std::sqrt(t2)), inv_t(1.0 / t), s(std::sin(t)), c(std::cos(t)) {}
};

inline So3FirstOrder FirstOrder(const ClosedForm& f) {
  const double i = f.inv_t, i2 = i * i, i3 = i2 * i, i4 = i2 * i2;
  So3FirstOrder k;
  k.s = f.s * i;
  k.a = (1.0 - f.c) * i2;
  k.b = (f.t - f.s) * i3;
  k.c1 = (f.t * f.s - 2.0 * (1.0 - f.c)) * i4;
  k.c2 = (3.0 * f.s - 2.0 * f.t - f.t * f.c) * i4 * i;
  return k;
}

inline So3FirstOrder FirstOrderSeries(double x) {
  return {EvaluateSeries(kSinc, x), EvaluateSeries(kA, x), EvaluateSeries(kB, x),
          EvaluateSeries(kC1, x), EvaluateSeries(kC2, x)};
}

/// ComputeSo3FirstOrder (so3.h).
inline So3FirstOrder So3FirstOrderOf(double t2) {
  return t2 >= 1.0 ? FirstOrder(ClosedForm(t2)) : FirstOrderSeries(t2);
}

// exp([q x]) = cos(t) I + s [q x] + a q q^T, with cos t = 1 - a t^2.
inline void Rotation(const So3FirstOrder& k, const Vector3& q, double t2, Matrix3* R) {
  const double c = 1.0 - k.a * t2;
  const Vector3 sq = k.s * q, aq = k.a * q;
  Matrix3& M = *R;
  M(0, 0) = c + aq.x() * q.x();
  M(1, 1) = c + aq.y() * q.y();
  M(2, 2) = c + aq.z() * q.z();
  const double xy = aq.x() * q.y(), xz = aq.x() * q.z(), yz = aq.y() * q.z();
  M(0, 1) = xy - sq.z();
  M(1, 0) = xy + sq.z();
  M(0, 2) = xz + sq.y();
  M(2, 0) = xz - sq.y();
  M(1, 2) = yz - sq.x();
  M(2, 1) = yz + sq.x();
}

// psi = J_r qd and psidot = J_r qdd + Jdot qd, with J_r u = u - a q x u + b q x (q x u) and
// Jdot qd = s (-c1 q x qd + c2 q x (q x qd)) + b qd x (q x qd), s = q . qd.
inline void Rates(const So3FirstOrder& k, const Vector3& q, const Vector3& qd, const Vector3& qdd,
                  Vector3* psi, Vector3* psidot) {
  const Vector3 qxqd = q.cross(qd);
  const Vector3 qxqxqd = q.cross(qxqd);
  if (psi) *psi = qd - k.a * qxqd + k.b * qxqxqd;
  if (psidot) {
    const Vector3 qxqdd = q.cross(qdd);
    const double s = q.dot(qd);
    *psidot = qdd - k.a * qxqdd + k.b * q.cross(qxqdd) + (s * k.c2) * qxqxqd - (s * k.c1) * qxqd +
              k.b * qd.cross(qxqd);
  }
}

/// ComputeSo3Motion (so3.h) for the hot loops.
inline void So3Motion(const Vector3& q, const Vector3& qd, const Vector3& qdd, Matrix3* R,
                      Vector3* psi, Vector3* psidot) {
  const double t2 = q.squaredNorm();
  const So3FirstOrder k = So3FirstOrderOf(t2);
  Rotation(k, q, t2, R);
  Rates(k, q, qd, qdd, psi, psidot);
}

/// A free joint with q = [t; r] (translation in the parent, rotation vector): R = exp([r x]),
/// psi = [u; w] = [R^T tdot; J_r rdot], psidot = [R^T tddot - w x u; J_r rddot + Jdot rdot].
inline void FreeJointMotion(const double* q, const double* qd, const double* qdd, Matrix3* R,
                            double* psi, double* psidot) {
  using CMap3 = Eigen::Map<const Vector3>;
  Vector3 w, wdot;
  So3Motion(CMap3(q + 3), CMap3(qd + 3), CMap3(qdd + 3), R, &w, &wdot);
  const Vector3 u = R->transpose() * CMap3(qd);
  Eigen::Map<Vector3>{psi} = u;
  Eigen::Map<Vector3>{psi + 3} = w;
  Eigen::Map<Vector3>{psidot} = R->transpose() * CMap3(qdd) - w.cross(u);
  Eigen::Map<Vector3>{psidot + 3} = wdot;
}

}  // namespace motid::internal
