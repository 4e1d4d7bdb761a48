// The forward recursion shared by kinematics and inverse dynamics (private header).
#pragma once

#include <cassert>
#include <cmath>

#include "motid/cmtm/data.h"
#include "motid/model/model.h"
#include "motid/spatial/motion.h"

namespace motid::internal {

/// K psi for joint `link` (a 6-vector in the link frame).
inline Vector6 ApplyK(const Model& model, int i, const double* x) {
  const Link& L = model.link(i);
  Vector6 out = Vector6::Zero();
  switch (TypeOf(L.joint)) {
    case JointType::kFixed: break;
    case JointType::kRevolute: out.tail<3>() = std::get<RevoluteJoint>(L.joint).axis * x[0]; break;
    case JointType::kPrismatic: out.head<3>() = std::get<PrismaticJoint>(L.joint).axis * x[0]; break;
    case JointType::kSpherical: out.tail<3>() = Eigen::Map<const Vector3>(x); break;
    case JointType::kFree: out = Eigen::Map<const Vector6>(x); break;
  }
  return out;
}

/// K^T f written to out[0 .. nv_i).
inline void ApplyKTranspose(const Model& model, int i, const Vector6& f, double* out) {
  const Link& L = model.link(i);
  switch (TypeOf(L.joint)) {
    case JointType::kFixed: break;
    case JointType::kRevolute: out[0] = std::get<RevoluteJoint>(L.joint).axis.dot(f.tail<3>()); break;
    case JointType::kPrismatic: out[0] = std::get<PrismaticJoint>(L.joint).axis.dot(f.head<3>()); break;
    case JointType::kSpherical: Eigen::Map<Vector3>{out} = f.tail<3>(); break;
    case JointType::kFree: Eigen::Map<Vector6>{out} = f; break;
  }
}

/// A_i^{p(i)} = A(p_i, R_i) A_J(q_i).
inline Transform RelativePose(const Link& L, const double* q) {
  if (const auto* r = std::get_if<RevoluteJoint>(&L.joint)) {
    // R_i exp(q [a x]) without forming the joint rotation separately.
    const Vector3& a = r->axis;
    const double s = std::sin(q[0]), c = std::cos(q[0]);
    const Matrix3& R0 = L.placement.R;
    // R0 (c I + s [a x] + (1 - c) a a^T)
    const Matrix3 R0ax = R0 * Skew(a);
    const Vector3 R0a = R0 * a;
    Transform T;
    T.R = c * R0 + s * R0ax + ((1.0 - c) * R0a) * a.transpose();
    T.p = L.placement.p;
    return T;
  }
  return L.placement * JointTransform(L.joint, q);
}

/// Forward pass: relative poses, psi/psidot, v, vdot (and world poses if kWorldPoses), with base
/// twist zero and base acceleration `vdot0` (world frame).
template <bool kWorldPoses>
void ForwardPass(const Model& model, const double* q, const double* qd, const double* qdd,
                 const Vector6& vdot0, Data* data) {
  const int n = model.num_links();
  for (int i = 0; i < n; ++i) {
    const Link& L = model.link(i);
    const int iv = L.idx_v;
    Transform& rel = data->pose_rel[i];
    rel = RelativePose(L, q + iv);
    double* psi = data->psi.data() + iv;
    double* psidot = data->psidot.data() + iv;
    ComputeJointVelocity(L.joint, q + iv, qd + iv, qdd + iv, psi, psidot);
    const Vector6 v_rel = ApplyK(model, i, psi);
    const Vector6 vdot_rel = ApplyK(model, i, psidot);
    data->v_rel[i] = v_rel;
    data->vdot_rel[i] = vdot_rel;
    const int p = L.parent;
    if (p < 0) {
      if constexpr (kWorldPoses) data->pose[i] = rel;
      data->v[i] = v_rel;
      data->vdot[i] = rel.ActInverse(vdot0) + vdot_rel;
    } else {
      if constexpr (kWorldPoses) data->pose[i] = data->pose[p] * rel;
      const Vector6 vp = rel.ActInverse(data->v[p]);                          // A^-1 v_p
      data->v[i] = vp + v_rel;                                                 // Eq. 46
      data->vdot[i] = rel.ActInverse(data->vdot[p]) + MotionCross(vp, v_rel) + vdot_rel;  // Eq. 48
    }
  }
}

}  // namespace motid::internal
