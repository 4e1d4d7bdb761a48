// Scalar 3-vector arithmetic for the per-link loops of the Jacobian pass (private header).
//
// The pass evaluates some forty cross products and inertia products per link; written on plain
// triples of doubles and forced inline they compile to straight-line code, where the general
// spatial operators of motid/spatial stay out of line in a long loop body. Each function states
// the operator of motid/spatial it evaluates; 6-vectors are pairs (linear, angular).
#pragma once

#include "motid/spatial/inertia.h"
#include "motid/spatial/transform.h"
#include "motid/spatial/types.h"

#if defined(__GNUC__) || defined(__clang__)
#define MOTID_FORCE_INLINE inline __attribute__((always_inline))
#else
#define MOTID_FORCE_INLINE inline
#endif

namespace motid::internal {

struct V3 {
  double x, y, z;
};

MOTID_FORCE_INLINE V3 operator+(const V3& a, const V3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
MOTID_FORCE_INLINE V3 operator-(const V3& a, const V3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
MOTID_FORCE_INLINE V3 operator*(double s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
MOTID_FORCE_INLINE double Dot(const V3& a, const V3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
MOTID_FORCE_INLINE V3 Cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
MOTID_FORCE_INLINE V3 Load(const double* p) { return {p[0], p[1], p[2]}; }
MOTID_FORCE_INLINE void Store(const V3& a, double* p) { p[0] = a.x, p[1] = a.y, p[2] = a.z; }

/// R v and R^T v for a column-major 3x3 matrix R (Eigen's layout).
MOTID_FORCE_INLINE V3 Mul(const double* R, const V3& v) {
  return {R[0] * v.x + R[3] * v.y + R[6] * v.z, R[1] * v.x + R[4] * v.y + R[7] * v.z,
          R[2] * v.x + R[5] * v.y + R[8] * v.z};
}
MOTID_FORCE_INLINE V3 MulT(const double* R, const V3& v) {
  return {R[0] * v.x + R[1] * v.y + R[2] * v.z, R[3] * v.x + R[4] * v.y + R[5] * v.z,
          R[6] * v.x + R[7] * v.y + R[8] * v.z};
}

/// A 6-vector [lin; ang].
struct V6 {
  V3 l, a;
};
MOTID_FORCE_INLINE V6 Load6(const double* p) { return {Load(p), Load(p + 3)}; }
MOTID_FORCE_INLINE void Store6(const V6& v, double* p) { Store(v.l, p), Store(v.a, p + 3); }
MOTID_FORCE_INLINE V6 operator+(const V6& a, const V6& b) { return {a.l + b.l, a.a + b.a}; }
MOTID_FORCE_INLINE V6 operator-(const V6& a, const V6& b) { return {a.l - b.l, a.a - b.a}; }
MOTID_FORCE_INLINE V6 operator*(double s, const V6& a) { return {s * a.l, s * a.a}; }
MOTID_FORCE_INLINE double Dot(const V6& a, const V6& b) { return Dot(a.l, b.l) + Dot(a.a, b.a); }

/// v1 . v2 = [v1.] v2 (MotionCross).
MOTID_FORCE_INLINE V6 MotionCross(const V6& v1, const V6& v2) {
  return {Cross(v1.a, v2.l) + Cross(v1.l, v2.a), Cross(v1.a, v2.a)};
}
/// [v.]^T f (MotionCrossTranspose), also [f.^] v.
MOTID_FORCE_INLINE V6 MotionCrossTranspose(const V6& v, const V6& f) {
  return {Cross(f.l, v.a), Cross(f.l, v.l) + Cross(f.a, v.a)};
}
/// A^-1 v (Transform::ActInverse) and A^T f (Transform::ActInverseForce) for A = (R, p).
MOTID_FORCE_INLINE V6 ActInverse(const double* R, const V3& p, const V6& v) {
  return {MulT(R, v.l - Cross(p, v.a)), MulT(R, v.a)};
}
MOTID_FORCE_INLINE V6 ActInverseForce(const double* R, const V3& p, const V6& f) {
  return {MulT(R, f.l), MulT(R, f.a - Cross(p, f.l))};
}

/// A symmetric 3x3 matrix by its distinct entries.
struct S3 {
  double xx, yy, zz, xy, xz, yz;
};
MOTID_FORCE_INLINE V3 Mul(const S3& S, const V3& v) {
  return {S.xx * v.x + S.xy * v.y + S.xz * v.z, S.xy * v.x + S.yy * v.y + S.yz * v.z,
          S.xz * v.x + S.yz * v.y + S.zz * v.z};
}
MOTID_FORCE_INLINE S3 LoadSym(const Matrix3& M) {
  return {M(0, 0), M(1, 1), M(2, 2), M(0, 1), M(0, 2), M(1, 2)};
}
MOTID_FORCE_INLINE Matrix3 ToMatrix(const S3& S) {
  Matrix3 M;
  M << S.xx, S.xy, S.xz, S.xy, S.yy, S.yz, S.xz, S.yz, S.zz;
  return M;
}

/// A spatial inertia (mass m, first moment h, inertia about the origin I; SpatialInertia).
struct Inertia {
  double m;
  V3 h;
  S3 I;
};
MOTID_FORCE_INLINE Inertia Load(const SpatialInertia& M) {
  return {M.mass(), Load(M.first_moment().data()), LoadSym(M.inertia_origin())};
}
MOTID_FORCE_INLINE SpatialInertia ToSpatialInertia(const Inertia& M) {
  return SpatialInertia::FromStandard(M.m, Vector3(M.h.x, M.h.y, M.h.z), ToMatrix(M.I));
}
/// M x (SpatialInertia::operator*).
MOTID_FORCE_INLINE V6 Apply(const Inertia& M, const V6& x) {
  return {M.m * x.l - Cross(M.h, x.a), Cross(M.h, x.l) + Mul(M.I, x.a)};
}
/// M x for a zero-mass inertia such as InertiaRate (the mass is not read).
MOTID_FORCE_INLINE V6 ApplyMassless(const Inertia& M, const V6& x) {
  return {Cross(x.a, M.h), Cross(M.h, x.l) + Mul(M.I, x.a)};
}

/// A^-T M A^-1 for the pose A = (R, p) of the body frame (SpatialInertia::Transformed).
MOTID_FORCE_INLINE Inertia Transformed(const Inertia& M, const double* R, const V3& p) {
  // Io' = R Io R^T - (p hr^T + hr p^T) - m p p^T + (2 hr.p + m |p|^2) E
  const V3 hr = Mul(R, M.h);
  const V3 c0 = {R[0], R[1], R[2]}, c1 = {R[3], R[4], R[5]}, c2 = {R[6], R[7], R[8]};
  // R Io R^T = sum over k, l of Io_kl c_k c_l^T, with X = R Io by columns.
  const V3 x0 = M.I.xx * c0 + M.I.xy * c1 + M.I.xz * c2;
  const V3 x1 = M.I.xy * c0 + M.I.yy * c1 + M.I.yz * c2;
  const V3 x2 = M.I.xz * c0 + M.I.yz * c1 + M.I.zz * c2;
  // (X R^T)_ab = x0_a R_b0 + x1_a R_b1 + x2_a R_b2, with R_bk = c_k.b
  const V3 mp = M.m * p;
  const V3 g = hr + mp;  // first moment in the new frame
  const double d = 2.0 * Dot(hr, p) + Dot(mp, p);
  Inertia out;
  out.m = M.m;
  out.h = g;
  out.I.xx = x0.x * c0.x + x1.x * c1.x + x2.x * c2.x - 2.0 * p.x * hr.x - p.x * mp.x + d;
  out.I.yy = x0.y * c0.y + x1.y * c1.y + x2.y * c2.y - 2.0 * p.y * hr.y - p.y * mp.y + d;
  out.I.zz = x0.z * c0.z + x1.z * c1.z + x2.z * c2.z - 2.0 * p.z * hr.z - p.z * mp.z + d;
  out.I.xy = x0.x * c0.y + x1.x * c1.y + x2.x * c2.y - p.x * g.y - hr.x * p.y;
  out.I.xz = x0.x * c0.z + x1.x * c1.z + x2.x * c2.z - p.x * g.z - hr.x * p.z;
  out.I.yz = x0.y * c0.z + x1.y * c1.z + x2.y * c2.z - p.y * g.z - hr.y * p.z;
  return out;
}

/// The rate of change of M for a body moving with twist v (InertiaRate).
MOTID_FORCE_INLINE Inertia Rate(const Inertia& M, const V6& v) {
  // [w x] Io - Io [w x] = C + C^T with C = [w x] Io; C_ab = (w x Io_col_b)_a.
  const V3& w = v.a;
  const V3& u = v.l;
  const V3 i0 = {M.I.xx, M.I.xy, M.I.xz}, i1 = {M.I.xy, M.I.yy, M.I.yz},
           i2 = {M.I.xz, M.I.yz, M.I.zz};
  const V3 k0 = Cross(w, i0), k1 = Cross(w, i1), k2 = Cross(w, i2);  // columns of C
  const double d = 2.0 * Dot(M.h, u);
  Inertia out;
  out.m = 0.0;
  out.h = M.m * u + Cross(w, M.h);
  out.I.xx = 2.0 * (k0.x - u.x * M.h.x) + d;
  out.I.yy = 2.0 * (k1.y - u.y * M.h.y) + d;
  out.I.zz = 2.0 * (k2.z - u.z * M.h.z) + d;
  out.I.xy = k1.x + k0.y - u.x * M.h.y - M.h.x * u.y;
  out.I.xz = k2.x + k0.z - u.x * M.h.z - M.h.x * u.z;
  out.I.yz = k2.y + k1.z - u.y * M.h.z - M.h.y * u.z;
  return out;
}

MOTID_FORCE_INLINE void AddTo(const Inertia& a, Inertia* b) {
  b->m += a.m;
  b->h = b->h + a.h;
  b->I.xx += a.I.xx, b->I.yy += a.I.yy, b->I.zz += a.I.zz;
  b->I.xy += a.I.xy, b->I.xz += a.I.xz, b->I.yz += a.I.yz;
}

}  // namespace motid::internal
