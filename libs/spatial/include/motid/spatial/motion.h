// Motion and force operators on 6-vectors ordered [linear; angular] (paper Eqs. 7, 8, 16).
#pragma once

#include "motid/spatial/skew.h"
#include "motid/spatial/types.h"

namespace motid {

/// [v.] (Eq. 8) for v = [v; omega]: [[omega x, v x], [O, omega x]].
Matrix6 MotionCross(const Vector6& v);

/// v1 . v2 = [v1.] v2 (Eq. 8), without forming the matrix.
inline Vector6 MotionCross(const Vector6& v1, const Vector6& v2) {
  Vector6 out;
  const auto w1 = v1.tail<3>();
  out.head<3>() = w1.cross(v2.head<3>()) + v1.head<3>().cross(v2.tail<3>());
  out.tail<3>() = w1.cross(v2.tail<3>());
  return out;
}

/// [v.]^T f for a motion vector v and a force f = [fhat; n], without forming the matrix.
inline Vector6 MotionCrossTranspose(const Vector6& v, const Vector6& f) {
  Vector6 out;
  const auto w = v.tail<3>();
  out.head<3>() = -w.cross(f.head<3>());
  out.tail<3>() = -v.head<3>().cross(f.head<3>()) - w.cross(f.tail<3>());
  return out;
}

/// [f.^] (Eq. 16) for f = [fhat; n]: [[O, fhat x], [fhat x, n x]]. Skew-symmetric, and
/// [v.]^T f == [f.^] v for every motion v (the property of Eq. 16 as corrected in docs/errata.md).
Matrix6 ForceCross(const Vector6& f);

}  // namespace motid
