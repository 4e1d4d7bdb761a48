#include "motid/spatial/inertia.h"

namespace motid {

SpatialInertia::SpatialInertia(double mass, const Vector3& com, const Matrix3& inertia_com)
    : m_(mass), h_(mass * com) {
  const Matrix3 cx = Skew(com);
  io_ = inertia_com - mass * cx * cx;  // Ic + m [c x][c x]^T (Eq. 11)
}

SpatialInertia SpatialInertia::FromStandard(double mass, const Vector3& first_moment,
                                            const Matrix3& inertia_origin) {
  SpatialInertia s;
  s.m_ = mass;
  s.h_ = first_moment;
  s.io_ = inertia_origin;
  return s;
}

Matrix3 SpatialInertia::inertia_com() const {
  if (m_ <= 0.0) return io_;
  const Matrix3 hx = Skew(h_);
  return io_ + hx * hx / m_;
}

Matrix6 SpatialInertia::Matrix() const {
  Matrix6 M;
  const Matrix3 hx = Skew(h_);
  M << m_ * Matrix3::Identity(), hx.transpose(), hx, io_;
  return M;
}

SpatialInertia SpatialInertia::Transformed(const Matrix3& R, const Vector3& p) const {
  // Linear in (m, h, Io), so it also serves unit parameter vectors of the regressor.
  const Vector3 hr = R * h_;
  const Matrix3 ior = R * io_ * R.transpose();
  const Matrix3 px = Skew(p);
  const Matrix3 hx = Skew(hr);
  return FromStandard(m_, hr + m_ * p, ior - hx * px - px * hx - m_ * px * px);
}

Matrix6 MatrixD(const Matrix6& M, const Vector6& v) {
  return -(ForceCross(M * v) + MotionCross(v).transpose() * M);
}

}  // namespace motid
