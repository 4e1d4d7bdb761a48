// The comprehensive motion transformation matrix X(A, v, vdot) (paper Eq. 17), the variation
// transform S(v, vdot) (Eqs. 24-25) and the 18-dimensional product operator [dxi.] (Eq. 26).
#pragma once

#include "motid/spatial/transform.h"
#include "motid/spatial/types.h"

namespace motid {

/// The CMTM of Eq. 17, stored by its three distinct 6x6 blocks
///   X = [[X1, O, O], [X2, X1, O], [X3, X2, X1]],
///   X1 = A, X2 = A [v.], X3 = 1/2 A ([vdot.] + [v.]^2).
class Cmtm {
 public:
  Cmtm() : x1_(Matrix6::Identity()), x2_(Matrix6::Zero()), x3_(Matrix6::Zero()) {}
  Cmtm(const Matrix6& x1, const Matrix6& x2, const Matrix6& x3) : x1_(x1), x2_(x2), x3_(x3) {}

  /// X(A, v, vdot) of Eq. 17 for the pose A and the body twist v and its derivative vdot.
  static Cmtm FromMotion(const Transform& A, const Vector6& v, const Vector6& vdot);

  const Matrix6& X1() const { return x1_; }
  const Matrix6& X2() const { return x2_; }
  const Matrix6& X3() const { return x3_; }

  /// Block-wise chain product (Eqs. 41-43).
  Cmtm operator*(const Cmtm& other) const;
  /// X^-1 = X(A^-1, -A v, -A vdot), formed block-wise.
  Cmtm Inverse() const;

  /// The pose A, twist v and its derivative vdot encoded by the blocks.
  Transform pose() const;
  Vector6 velocity() const;
  Vector6 acceleration() const;

  /// Dense 18x18 form, for tests and for documenting the identities.
  Matrix18 Dense() const;

 private:
  Matrix6 x1_, x2_, x3_;
};

/// S(v, vdot) of Eq. 24: dxi = S dx (Eq. 23).
Matrix18 MatrixS(const Vector6& v, const Vector6& vdot);
/// S^-1 of Eq. 25.
Matrix18 MatrixSInverse(const Vector6& v, const Vector6& vdot);
/// [dxi.] of Eq. 26 for dxi = [dalpha; dzeta; deta].
Matrix18 XiCross(const Vector18& dxi);

}  // namespace motid
