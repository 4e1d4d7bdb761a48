#include "motid/spatial/transform.h"

namespace motid {

Matrix6 Transform::Matrix() const {
  Matrix6 a;
  a << R, Skew(p) * R, Matrix3::Zero(), R;
  return a;
}

Matrix6 Transform::ForceMatrix() const {
  Matrix6 a;
  a << R, Matrix3::Zero(), Skew(p) * R, R;
  return a;
}

}  // namespace motid
