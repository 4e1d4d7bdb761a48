// Spatial inertia M (paper Eq. 11), rigid-body equations of motion (Eq. 13) and their variation
// matrix D (Eq. 15, corrected).
#pragma once

#include "motid/spatial/motion.h"
#include "motid/spatial/types.h"

namespace motid {

/// Inertial properties of one rigid body in its own frame: mass m [kg], centre of mass c [m] and
/// inertia Ic about the centre of mass [kg m^2]. Internally kept as the 10 standard parameters
/// (m, first moment h = m c, inertia about the frame origin Io = Ic + m [c x][c x]^T).
class SpatialInertia {
 public:
  SpatialInertia() = default;
  /// @param mass  m >= 0 [kg]; @param com  c [m]; @param inertia_com  Ic (symmetric) [kg m^2].
  SpatialInertia(double mass, const Vector3& com, const Matrix3& inertia_com);

  /// From the standard parameters: mass, first moment h = m c, inertia Io about the frame origin.
  static SpatialInertia FromStandard(double mass, const Vector3& first_moment,
                                     const Matrix3& inertia_origin);

  double mass() const { return m_; }
  const Vector3& first_moment() const { return h_; }
  /// Centre of mass; zero for a massless body.
  Vector3 com() const { return m_ > 0.0 ? Vector3(h_ / m_) : Vector3::Zero(); }
  /// Inertia about the frame origin, Io.
  const Matrix3& inertia_origin() const { return io_; }
  /// Inertia about the centre of mass, Ic.
  Matrix3 inertia_com() const;

  /// M of Eq. 11 as a dense 6x6 matrix.
  Matrix6 Matrix() const;

  /// M v for a twist v.
  Vector6 operator*(const Vector6& v) const {
    Vector6 out;
    out.head<3>() = m_ * v.head<3>() - h_.cross(v.tail<3>());
    out.tail<3>() = h_.cross(v.head<3>()) + io_ * v.tail<3>();
    return out;
  }

  /// The same body expressed in a parent frame: M' = A^-T M A^-1 for the pose (p, R) of this
  /// frame in the parent.
  SpatialInertia Transformed(const Matrix3& R, const Vector3& p) const;

  SpatialInertia operator+(const SpatialInertia& other) const {
    return FromStandard(m_ + other.m_, h_ + other.h_, io_ + other.io_);
  }
  SpatialInertia& operator+=(const SpatialInertia& other) {
    m_ += other.m_;
    h_ += other.h_;
    io_ += other.io_;
    return *this;
  }

 private:
  double m_ = 0.0;
  Vector3 h_ = Vector3::Zero();
  Matrix3 io_ = Matrix3::Zero();
};

/// The rate of change of M for a body moving with twist v, both in the same fixed frame:
/// -([v.]^T M + M [v.]). It has the form of a spatial inertia of zero mass (first moment
/// m v_lin + omega x h, inertia [omega x] Io - Io [omega x] - (v_lin h^T + h v_lin^T) +
/// 2 (h . v_lin) E), so sums and products keep the 10-parameter form.
inline SpatialInertia InertiaRate(const SpatialInertia& M, const Vector6& v) {
  const auto u = v.head<3>();
  const auto w = v.tail<3>();
  const Vector3& h = M.first_moment();
  const Matrix3& io = M.inertia_origin();
  Matrix3 c;  // [omega x] Io
  for (int k = 0; k < 3; ++k) c.col(k) = w.cross(io.col(k));
  Matrix3 rate = c + c.transpose();
  const Matrix3 uh = u * h.transpose();
  rate -= uh + uh.transpose();
  rate.diagonal().array() += 2.0 * h.dot(u);
  return SpatialInertia::FromStandard(0.0, M.mass() * u + w.cross(h), rate);
}

/// M [x.] for a spatial inertia M and a motion vector x, by 3x3 blocks.
Matrix6 InertiaTimesMotionCross(const SpatialInertia& M, const Vector6& x);

/// Eq. 13: f = M vdot - [v.]^T M v, the inertial force of a body in its own frame.
inline Vector6 RigidBodyForce(const SpatialInertia& M, const Vector6& v, const Vector6& vdot) {
  return M * vdot - MotionCrossTranspose(v, M * v);
}

/// D of Eq. 15 in its corrected form D = -([(M v).^] + [v.]^T M), so that the variation of Eq. 13
/// is df = M dvdot + D dv (Eq. 14 corrected; see docs/errata.md).
Matrix6 MatrixD(const Matrix6& M, const Vector6& v);

}  // namespace motid
