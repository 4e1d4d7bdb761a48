// The skew operator [x x] of paper Eq. 3.
#pragma once

#include "motid/spatial/types.h"

namespace motid {

/// [x x] (Eq. 3): the 3x3 matrix with Skew(x) * y == x.cross(y).
inline Matrix3 Skew(const Vector3& x) {
  Matrix3 s;
  s << 0.0, -x.z(), x.y(),  //
      x.z(), 0.0, -x.x(),   //
      -x.y(), x.x(), 0.0;
  return s;
}

/// The inverse of Skew(): the vector of the skew-symmetric part of `m`.
inline Vector3 Unskew(const Matrix3& m) {
  return 0.5 * Vector3(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

}  // namespace motid
