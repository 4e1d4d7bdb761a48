#include "motid/spatial/cmtm.h"

#include "motid/spatial/motion.h"

namespace motid {

Cmtm Cmtm::FromMotion(const Transform& A, const Vector6& v, const Vector6& vdot) {
  const Matrix6 a = A.Matrix();
  const Matrix6 vx = MotionCross(v);
  return Cmtm(a, a * vx, 0.5 * a * (MotionCross(vdot) + vx * vx));
}

Cmtm Cmtm::operator*(const Cmtm& o) const {
  return Cmtm(x1_ * o.x1_,                               // Eq. 41
              x1_ * o.x2_ + x2_ * o.x1_,                 // Eq. 42
              x3_ * o.x1_ + x2_ * o.x2_ + x1_ * o.x3_);  // Eq. 43
}

Cmtm Cmtm::Inverse() const {
  const Matrix6 y1 = pose().Inverse().Matrix();
  const Matrix6 y2 = -y1 * x2_ * y1;
  const Matrix6 y3 = -y1 * (x3_ * y1 + x2_ * y2);
  return Cmtm(y1, y2, y3);
}

Transform Cmtm::pose() const {
  const Matrix3 R = x1_.topLeftCorner<3, 3>();
  const Matrix3 px = x1_.topRightCorner<3, 3>() * R.transpose();
  return Transform(R, Unskew(px));
}

namespace {
Vector6 VeeMotion(const Matrix6& m) {
  Vector6 v;
  v << Unskew(m.topRightCorner<3, 3>()), Unskew(m.topLeftCorner<3, 3>());
  return v;
}
}  // namespace

Vector6 Cmtm::velocity() const { return VeeMotion(pose().Inverse().Matrix() * x2_); }

Vector6 Cmtm::acceleration() const {
  const Matrix6 vx = MotionCross(velocity());
  return VeeMotion(2.0 * pose().Inverse().Matrix() * x3_ - vx * vx);
}

Matrix18 Cmtm::Dense() const {
  Matrix18 X = Matrix18::Zero();
  for (int i = 0; i < 3; ++i) X.block<6, 6>(6 * i, 6 * i) = x1_;
  X.block<6, 6>(6, 0) = x2_;
  X.block<6, 6>(12, 6) = x2_;
  X.block<6, 6>(12, 0) = x3_;
  return X;
}

Matrix18 MatrixS(const Vector6& v, const Vector6& vdot) {
  const Matrix6 vx = MotionCross(v);
  const Matrix6 E = Matrix6::Identity();
  Matrix18 S = Matrix18::Zero();
  S.block<6, 6>(0, 0) = E;
  S.block<6, 6>(6, 0) = -vx;
  S.block<6, 6>(6, 6) = E;
  S.block<6, 6>(12, 0) = -0.5 * (MotionCross(vdot) - vx * vx);
  S.block<6, 6>(12, 6) = -0.5 * vx;
  S.block<6, 6>(12, 12) = 0.5 * E;
  return S;
}

Matrix18 MatrixSInverse(const Vector6& v, const Vector6& vdot) {
  const Matrix6 vx = MotionCross(v);
  const Matrix6 E = Matrix6::Identity();
  Matrix18 S = Matrix18::Zero();
  S.block<6, 6>(0, 0) = E;
  S.block<6, 6>(6, 0) = vx;
  S.block<6, 6>(6, 6) = E;
  S.block<6, 6>(12, 0) = MotionCross(vdot);
  S.block<6, 6>(12, 6) = vx;
  S.block<6, 6>(12, 12) = 2.0 * E;
  return S;
}

Matrix18 XiCross(const Vector18& dxi) {
  const Matrix6 a = MotionCross(dxi.segment<6>(0));
  const Matrix6 z = MotionCross(dxi.segment<6>(6));
  const Matrix6 e = MotionCross(dxi.segment<6>(12));
  Matrix18 X = Matrix18::Zero();
  for (int i = 0; i < 3; ++i) X.block<6, 6>(6 * i, 6 * i) = a;
  X.block<6, 6>(6, 0) = z;
  X.block<6, 6>(12, 6) = z;
  X.block<6, 6>(12, 0) = e;
  return X;
}

}  // namespace motid
