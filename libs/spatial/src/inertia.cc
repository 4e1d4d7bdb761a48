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
  // Io' = R Io R^T - [hr x][p x] - [p x][hr x] - m [p x]^2 with [a x][b x] = b a^T - (a.b) E.
  const Vector3 hr = R * h_;
  Matrix3 io = R * io_ * R.transpose();
  const Matrix3 cross = p * hr.transpose();
  io -= cross + cross.transpose() + m_ * (p * p.transpose());
  io.diagonal().array() += 2.0 * hr.dot(p) + m_ * p.squaredNorm();
  return FromStandard(m_, hr + m_ * p, io);
}

Matrix6 InertiaTimesMotionCross(const SpatialInertia& M, const Vector6& x) {
  // M = [[m E, -[h x]], [[h x], Io]], [x.] = [[[w x], [u x]], [O, [w x]]] for x = [u; w], and
  // [a x][b x] = b a^T - (a.b) E.
  const Vector3 u = x.head<3>(), w = x.tail<3>();
  const Vector3& h = M.first_moment();
  const double m = M.mass();
  Matrix3 hw = w * h.transpose();  // [h x][w x]
  hw.diagonal().array() -= h.dot(w);
  Matrix3 hu = u * h.transpose();  // [h x][u x]
  hu.diagonal().array() -= h.dot(u);
  const Matrix3 wx = Skew(w);
  Matrix6 out;
  out.topLeftCorner<3, 3>() = m * wx;
  out.topRightCorner<3, 3>() = m * Skew(u) - hw;
  out.bottomLeftCorner<3, 3>() = hw;
  out.bottomRightCorner<3, 3>() = hu + M.inertia_origin() * wx;
  return out;
}

Matrix6 MatrixD(const Matrix6& M, const Vector6& v) {
  return -(ForceCross(M * v) + MotionCross(v).transpose() * M);
}

}  // namespace motid
