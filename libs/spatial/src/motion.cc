#include "motid/spatial/motion.h"

namespace motid {

Matrix6 MotionCross(const Vector6& v) {
  Matrix6 m;
  const Matrix3 w = Skew(v.tail<3>());
  m << w, Skew(v.head<3>()), Matrix3::Zero(), w;
  return m;
}

Matrix6 ForceCross(const Vector6& f) {
  Matrix6 m;
  const Matrix3 fx = Skew(f.head<3>());
  m << Matrix3::Zero(), fx, fx, Skew(f.tail<3>());
  return m;
}

}  // namespace motid
