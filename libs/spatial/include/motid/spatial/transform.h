// Rigid transforms and their 6x6 action A(p, R) (paper Eq. 6).
#pragma once

#include "motid/spatial/skew.h"
#include "motid/spatial/types.h"

namespace motid {

/// Pose (p, R) of a frame in a reference frame. Its matrix is A(p, R) of Eq. 6, which maps a twist
/// [v; omega] given in this frame to the reference frame; A^-T maps wrenches the same way.
struct Transform {
  Matrix3 R = Matrix3::Identity();
  Vector3 p = Vector3::Zero();

  Transform() = default;
  Transform(const Matrix3& rotation, const Vector3& translation) : R(rotation), p(translation) {}

  static Transform Identity() { return Transform(); }

  /// Composition: (*this) * other == A(this) A(other).
  Transform operator*(const Transform& other) const {
    return Transform(R * other.R, p + R * other.p);
  }

  /// A^-1 = A(-R^T p, R^T).
  Transform Inverse() const {
    const Matrix3 rt = R.transpose();
    return Transform(rt, -(rt * p));
  }

  /// A v for a twist v (child -> reference).
  Vector6 Act(const Vector6& v) const {
    Vector6 out;
    out.tail<3>() = R * v.tail<3>();
    out.head<3>() = R * v.head<3>() + p.cross(out.tail<3>());
    return out;
  }

  /// A^-1 v for a twist v (reference -> child).
  Vector6 ActInverse(const Vector6& v) const {
    Vector6 out;
    out.head<3>() = R.transpose() * (v.head<3>() - p.cross(v.tail<3>()));
    out.tail<3>() = R.transpose() * v.tail<3>();
    return out;
  }

  /// A^-T f for a wrench f = [force; moment] (child -> reference).
  Vector6 ActForce(const Vector6& f) const {
    Vector6 out;
    out.head<3>() = R * f.head<3>();
    out.tail<3>() = R * f.tail<3>() + p.cross(out.head<3>());
    return out;
  }

  /// A^T f for a wrench f (reference -> child).
  Vector6 ActInverseForce(const Vector6& f) const {
    Vector6 out;
    out.head<3>() = R.transpose() * f.head<3>();
    out.tail<3>() = R.transpose() * (f.tail<3>() - p.cross(f.head<3>()));
    return out;
  }

  /// A(p, R) of Eq. 6 as a dense 6x6 matrix.
  Matrix6 Matrix() const;
  /// A^-T as a dense 6x6 matrix (the wrench map).
  Matrix6 ForceMatrix() const;
};

/// A(p, R) of Eq. 6.
inline Matrix6 MatrixA(const Vector3& p, const Matrix3& R) { return Transform(R, p).Matrix(); }

}  // namespace motid
