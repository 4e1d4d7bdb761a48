#include "motid/model/joint.h"

#include <cmath>

#include "motid/spatial/skew.h"
#include "motid/spatial/so3.h"
#include "motid/spatial/so3_kernels.h"

namespace motid {

namespace {
using CMap3 = Eigen::Map<const Vector3>;
using Map3 = Eigen::Map<Vector3>;

// exp(theta [a x]) for a unit axis a.
Matrix3 AxisRotation(const Vector3& a, double theta) {
  const double s = std::sin(theta), c = std::cos(theta), t = 1.0 - c;
  Matrix3 R;
  R << t * a.x() * a.x() + c, t * a.x() * a.y() - s * a.z(), t * a.x() * a.z() + s * a.y(),
      t * a.x() * a.y() + s * a.z(), t * a.y() * a.y() + c, t * a.y() * a.z() - s * a.x(),
      t * a.x() * a.z() - s * a.y(), t * a.y() * a.z() + s * a.x(), t * a.z() * a.z() + c;
  return R;
}
}  // namespace

std::string_view JointTypeName(JointType type) {
  switch (type) {
    case JointType::kFixed:
      return "fixed";
    case JointType::kRevolute:
      return "revolute";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kSpherical:
      return "spherical";
    case JointType::kFree:
      return "free";
    case JointType::kCoupled:
      return "coupled";
  }
  return "unknown";
}

int JointDof(const Joint& joint) {
  if (const auto* c = std::get_if<CoupledJoint>(&joint)) return c->num_coordinates;
  constexpr int kDof[] = {0, 1, 1, 3, 6};
  return kDof[joint.index()];
}

MotionSubspace JointMotionSubspace(const Joint& joint) {
  MotionSubspace K(6, JointDof(joint));
  K.setZero();
  switch (TypeOf(joint)) {
    case JointType::kFixed:
      break;
    case JointType::kRevolute:
      K.block<3, 1>(3, 0) = std::get<RevoluteJoint>(joint).axis;
      break;
    case JointType::kPrismatic:
      K.block<3, 1>(0, 0) = std::get<PrismaticJoint>(joint).axis;
      break;
    case JointType::kSpherical:
      K.block<3, 3>(3, 0).setIdentity();
      break;
    case JointType::kFree:
      K.setIdentity();
      break;
    case JointType::kCoupled: {
      const double zero[6] = {};
      const CoupledJoint& c = std::get<CoupledJoint>(joint);
      K = CoupledJointSubspace(c, zero).leftCols(c.num_coordinates);
      break;
    }
  }
  return K;
}

Transform JointTransform(const Joint& joint, const double* q) {
  switch (TypeOf(joint)) {
    case JointType::kFixed:
      return Transform();
    case JointType::kRevolute:
      return Transform(AxisRotation(std::get<RevoluteJoint>(joint).axis, q[0]), Vector3::Zero());
    case JointType::kPrismatic:
      return Transform(Matrix3::Identity(), q[0] * std::get<PrismaticJoint>(joint).axis);
    case JointType::kSpherical:
      return Transform(ExpSO3(CMap3(q)), Vector3::Zero());
    case JointType::kFree:
      return Transform(ExpSO3(CMap3(q + 3)), CMap3(q));
    case JointType::kCoupled:
      return CoupledJointTransform(std::get<CoupledJoint>(joint), q);
  }
  return Transform();
}

void ComputeJointVelocity(const Joint& joint, const double* q, const double* qd, const double* qdd,
                          double* psi, double* psidot) {
  switch (TypeOf(joint)) {
    case JointType::kFixed:
      return;
    case JointType::kRevolute:
    case JointType::kPrismatic:
      psi[0] = qd[0];
      psidot[0] = qdd[0];
      return;
    case JointType::kCoupled:
      for (int k = 0; k < JointDof(joint); ++k) {
        psi[k] = qd[k];
        psidot[k] = qdd[k];
      }
      return;
    case JointType::kSpherical: {
      Vector3 w, wdot;
      ComputeSo3Motion(CMap3(q), CMap3(qd), CMap3(qdd), nullptr, &w, &wdot);
      Map3{psi} = w;
      Map3{psidot} = wdot;
      return;
    }
    case JointType::kFree: {
      Matrix3 R;
      internal::FreeJointMotion(q, qd, qdd, &R, psi, psidot);
      return;
    }
  }
}

void ComputeCoordinateMap(const Joint& joint, const double* q, const double* qd, const double* qdd,
                          CoordinateMap* Q) {
  const int n = JointDof(joint);
  Q->setZero(3 * n, 3 * n);
  switch (TypeOf(joint)) {
    case JointType::kFixed:
      return;
    case JointType::kRevolute:
    case JointType::kPrismatic:
    case JointType::kCoupled:
      Q->setIdentity(3 * n, 3 * n);
      return;
    case JointType::kSpherical: {
      const So3Derivatives d = ComputeSo3Derivatives(CMap3(q), CMap3(qd), CMap3(qdd));
      Q->block<3, 3>(0, 0) = d.Jr;
      Q->block<3, 3>(3, 0) = d.W_qd;
      Q->block<3, 3>(3, 3) = d.Jr;
      Q->block<3, 3>(6, 0) = d.W_qdd + d.Z_qd;
      Q->block<3, 3>(6, 3) = d.W_qd + d.Jdot;
      Q->block<3, 3>(6, 6) = d.Jr;
      return;
    }
    case JointType::kFree: {
      // Column blocks: [dt, dr | dtd, drd | dtdd, drdd]; rows: [dtheta | dpsi | dpsidot], each
      // [linear; angular].
      So3Derivatives d;
      Matrix3 R;
      ComputeSo3MotionAndDerivatives(CMap3(q + 3), CMap3(qd + 3), CMap3(qdd + 3), &R, nullptr,
                                     nullptr, &d);
      const Matrix3 Rt = R.transpose();
      const Vector3 u = Rt * CMap3(qd);  // linear body velocity
      const Vector3 a = Rt * CMap3(qdd);
      const Vector3 w = d.Jr * CMap3(qd + 3);
      const Matrix3 ux = Skew(u), wx = Skew(w);
      // dtheta
      Q->block<3, 3>(0, 0) = Rt;
      Q->block<3, 3>(3, 3) = d.Jr;
      // dpsi: lin = R^T td, ang = J_r rd
      Q->block<3, 3>(6, 3) = ux * d.Jr;
      Q->block<3, 3>(6, 6) = Rt;
      Q->block<3, 3>(9, 3) = d.W_qd;
      Q->block<3, 3>(9, 9) = d.Jr;
      // dpsidot: lin = R^T tdd - w x u, ang = J_r rdd + Jdot rd
      Q->block<3, 3>(12, 3) = Skew(a) * d.Jr + ux * d.W_qd - wx * ux * d.Jr;
      Q->block<3, 3>(12, 6) = -wx * Rt;
      Q->block<3, 3>(12, 9) = ux * d.Jr;
      Q->block<3, 3>(12, 12) = Rt;
      Q->block<3, 3>(15, 3) = d.W_qdd + d.Z_qd;
      Q->block<3, 3>(15, 9) = d.W_qd + d.Jdot;
      Q->block<3, 3>(15, 15) = d.Jr;
      return;
    }
  }
}

}  // namespace motid
