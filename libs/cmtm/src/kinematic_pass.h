// The forward recursion shared by kinematics and inverse dynamics (private header).
#pragma once

#include <cassert>
#include <cmath>

#include "coupled_pass.h"
#include "motid/cmtm/data.h"
#include "motid/model/model.h"
#include "motid/spatial/inertia.h"
#include "motid/spatial/motion.h"
#include "motid/spatial/so3_kernels.h"

namespace motid::internal {

/// K x for the joint of link i (a 6-vector in the link frame) for x of size nv_i.
inline Vector6 ApplyK(const Model& model, int i, const double* x) {
  Vector6 out = Vector6::Zero();
  switch (model.joint_type(i)) {
    case JointType::kFixed:
      break;
    case JointType::kRevolute:
      out.tail<3>() = model.joint_axis(i) * x[0];
      break;
    case JointType::kPrismatic:
      out.head<3>() = model.joint_axis(i) * x[0];
      break;
    case JointType::kSpherical:
      out.tail<3>() = Eigen::Map<const Vector3>(x);
      break;
    case JointType::kFree:
      out = Eigen::Map<const Vector6>(x);
      break;
    case JointType::kCoupled:  // K(q) is in Data (coupled_pass.h)
      assert(false);
      break;
  }
  return out;
}

/// K^T f written to out[0 .. nv_i).
inline void ApplyKTranspose(const Model& model, int i, const Vector6& f, double* out) {
  switch (model.joint_type(i)) {
    case JointType::kFixed:
      break;
    case JointType::kRevolute:
      out[0] = model.joint_axis(i).dot(f.tail<3>());
      break;
    case JointType::kPrismatic:
      out[0] = model.joint_axis(i).dot(f.head<3>());
      break;
    case JointType::kSpherical:
      Eigen::Map<Vector3>{out} = f.tail<3>();
      break;
    case JointType::kFree:
      Eigen::Map<Vector6>{out} = f;
      break;
    case JointType::kCoupled:  // K(q) is in Data (coupled_pass.h)
      assert(false);
      break;
  }
}

/// A_i^{p(i)} = A(p_i, R_i) A_J(q_i).
inline void RelativePose(const Model& model, int i, const double* q, Transform* T) {
  const Link& L = model.link(i);
  switch (model.joint_type(i)) {
    case JointType::kRevolute: {
      const Model::RevoluteTerms& c = model.revolute_terms(i);
      const double s = std::sin(q[0]), co = std::cos(q[0]);
      T->R = c.C0 + co * c.C1 + s * c.C2;
      T->p = L.placement.p;
      return;
    }
    case JointType::kPrismatic:
      T->R = L.placement.R;
      T->p = L.placement.p + (q[0] * L.placement.R) * model.joint_axis(i);
      return;
    case JointType::kFixed:
      *T = L.placement;
      return;
    default:
      *T = L.placement * JointTransform(L.joint, q);
      return;
  }
}

/// psi, psidot of the joint of link i; 1-DOF joints inline.
inline void JointVelocity(const Model& model, int i, const double* q, const double* qd,
                          const double* qdd, double* psi, double* psidot) {
  switch (model.joint_type(i)) {
    case JointType::kRevolute:
    case JointType::kPrismatic:
      psi[0] = qd[0];
      psidot[0] = qdd[0];
      return;
    case JointType::kFixed:
      return;
    default:
      ComputeJointVelocity(model.link(i).joint, q, qd, qdd, psi, psidot);
      return;
  }
}

/// The relative pose A_i^{p(i)} and psi, psidot of the joint of link i together, so that a
/// rotation-vector joint evaluates its trigonometry once (ComputeSo3Motion).
inline void RelativePoseAndRates(const Model& model, int i, const double* q, const double* qd,
                                 const double* qdd, Transform* T, double* psi, double* psidot) {
  using CMap3 = Eigen::Map<const Vector3>;
  const Link& L = model.link(i);
  switch (model.joint_type(i)) {
    case JointType::kSpherical: {
      Vector3 w, wdot;
      if (L.placement.R == Matrix3::Identity()) {
        So3Motion(CMap3(q), CMap3(qd), CMap3(qdd), &T->R, &w, &wdot);
      } else {
        Matrix3 RJ;
        So3Motion(CMap3(q), CMap3(qd), CMap3(qdd), &RJ, &w, &wdot);
        T->R.noalias() = L.placement.R * RJ;
      }
      T->p = L.placement.p;
      Eigen::Map<Vector3>{psi} = w;
      Eigen::Map<Vector3>{psidot} = wdot;
      return;
    }
    case JointType::kFree: {
      Matrix3 RJ;
      FreeJointMotion(q, qd, qdd, &RJ, psi, psidot);
      T->R.noalias() = L.placement.R * RJ;
      T->p = L.placement.p;
      T->p.noalias() += L.placement.R * CMap3(q);
      return;
    }
    case JointType::kCoupled:  // its rates come with K(q) (SetCoupledJointMotion)
      RelativePose(model, i, q, T);
      return;
    default:
      RelativePose(model, i, q, T);
      JointVelocity(model, i, q, qd, qdd, psi, psidot);
      return;
  }
}

/// Forward pass: relative poses, psi/psidot, v, vdot (and world poses if kWorldPoses, link forces
/// f_i = f_joint_i of Eq. 13 if kForces), with base twist zero and base acceleration `vdot0`.
template <bool kWorldPoses, bool kForces>
void ForwardPass(const Model& model, const double* q, const double* qd, const double* qdd,
                 const Vector6& vdot0, Data* data) {
  const int n = model.num_links();
  for (int i = 0; i < n; ++i) {
    const int iv = model.link(i).idx_v;
    Transform& rel = data->pose_rel[i];
    const JointType type = model.joint_type(i);
    if (type == JointType::kRevolute || type == JointType::kFixed || type == JointType::kPrismatic)
      RelativePose(model, i, q + iv, &rel);
    else
      RelativePoseAndRates(model, i, q + iv, qd + iv, qdd + iv, &rel, data->psi.data() + iv,
                           data->psidot.data() + iv);
    const int p = model.parent(i);
    if constexpr (kWorldPoses) data->pose[i] = p < 0 ? rel : data->pose[p] * rel;
    Vector6& v = data->v[i];
    Vector6& vdot = data->vdot[i];
    const Vector6& vp_parent = p < 0 ? Vector6::Zero().eval() : data->v[p];
    const Vector6& ap_parent = p < 0 ? vdot0 : data->vdot[p];
    if (type == JointType::kRevolute) {
      // K = [0; a]: v = A^-1 v_p + [0; a qd], vdot = A^-1 vdot_p + (A^-1 v_p) . [0; a qd] +
      // [0; a qdd] (Eqs. 46, 48) with 3-vector operations only.
      const Vector3& a = model.joint_axis(i);
      data->psi[iv] = qd[iv];
      data->psidot[iv] = qdd[iv];
      const Vector3 w_rel = a * qd[iv];
      const Matrix3& R = rel.R;
      const Vector3 x_lin =
          R.transpose() * (vp_parent.head<3>() - rel.p.cross(vp_parent.tail<3>()));
      const Vector3 x_ang = R.transpose() * vp_parent.tail<3>();
      const Vector3 y_lin =
          R.transpose() * (ap_parent.head<3>() - rel.p.cross(ap_parent.tail<3>()));
      const Vector3 y_ang = R.transpose() * ap_parent.tail<3>();
      v.head<3>() = x_lin;
      v.tail<3>() = x_ang + w_rel;
      vdot.head<3>() = y_lin + x_lin.cross(w_rel);
      vdot.tail<3>() = y_ang + x_ang.cross(w_rel) + a * qdd[iv];
      Vector6& v_rel = data->v_rel[i];
      v_rel.head<3>().setZero();
      v_rel.tail<3>() = w_rel;
      Vector6& vdot_rel = data->vdot_rel[i];
      vdot_rel.head<3>().setZero();
      vdot_rel.tail<3>() = a * qdd[iv];
    } else if (type == JointType::kSpherical) {
      // K psi = [0; w]: the same 3-vector operations with w = psi, wdot = psidot (written out
      // like the revolute branch: one shared helper measured 5 % slower on revolute chains).
      const Eigen::Map<const Vector3> w_rel(data->psi.data() + iv);
      const Eigen::Map<const Vector3> wdot_rel(data->psidot.data() + iv);
      const Matrix3& R = rel.R;
      const Vector3 x_lin =
          R.transpose() * (vp_parent.head<3>() - rel.p.cross(vp_parent.tail<3>()));
      const Vector3 x_ang = R.transpose() * vp_parent.tail<3>();
      const Vector3 y_lin =
          R.transpose() * (ap_parent.head<3>() - rel.p.cross(ap_parent.tail<3>()));
      const Vector3 y_ang = R.transpose() * ap_parent.tail<3>();
      v.head<3>() = x_lin;
      v.tail<3>() = x_ang + w_rel;
      vdot.head<3>() = y_lin + x_lin.cross(w_rel);
      vdot.tail<3>() = y_ang + x_ang.cross(w_rel) + wdot_rel;
      Vector6& v_rel = data->v_rel[i];
      v_rel.head<3>().setZero();
      v_rel.tail<3>() = w_rel;
      Vector6& vdot_rel = data->vdot_rel[i];
      vdot_rel.head<3>().setZero();
      vdot_rel.tail<3>() = wdot_rel;
    } else if (type == JointType::kFixed) {
      v = rel.ActInverse(vp_parent);  // K is empty: Eqs. 46, 48 without joint terms
      vdot = rel.ActInverse(ap_parent);
      data->v_rel[i].setZero();
      data->vdot_rel[i].setZero();
    } else {
      double* psi = data->psi.data() + iv;
      double* psidot = data->psidot.data() + iv;
      if (type == JointType::kCoupled) {
        SetCoupledJointMotion(model, i, q, qd, qdd, data);
      } else {
        if (type != JointType::kFree)
          JointVelocity(model, i, q + iv, qd + iv, qdd + iv, psi, psidot);
        data->v_rel[i] = ApplyK(model, i, psi);
        data->vdot_rel[i] = ApplyK(model, i, psidot);
      }
      const Vector6 v_rel = data->v_rel[i];
      const Vector6 vdot_rel = data->vdot_rel[i];
      const Vector6 vp = rel.ActInverse(vp_parent);                          // A^-1 v_p
      v = vp + v_rel;                                                        // Eq. 46
      vdot = rel.ActInverse(ap_parent) + MotionCross(vp, v_rel) + vdot_rel;  // Eq. 48
    }
    if constexpr (kForces) {
      data->f[i] = RigidBodyForce(model.link(i).inertia, v, vdot);  // Eq. 13
      data->f_joint[i] = data->f[i];
    }
  }
}

/// Backward pass of inverse dynamics after ForwardPass<*, true>: joint constraint forces (Eq. 38)
/// and torques (Eq. 39).
inline void BackwardForcePass(const Model& model, Data* data) {
  for (int i = model.num_links() - 1; i >= 0; --i) {
    const Vector6& fj = data->f_joint[i];
    if (model.joint_type(i) == JointType::kCoupled)
      CoupledKTranspose(model, i, *data, fj, data->tau.data() + model.link(i).idx_v);
    else
      ApplyKTranspose(model, i, fj, data->tau.data() + model.link(i).idx_v);  // Eq. 39
    const int p = model.parent(i);
    if (p >= 0) data->f_joint[p] += data->pose_rel[i].ActForce(fj);  // Eq. 38
  }
}

/// The base acceleration that puts gravity into inverse dynamics: vdot_0 = [-g; 0].
inline Vector6 GravityBaseAcceleration(const Model& model) {
  Vector6 a = Vector6::Zero();
  a.head<3>() = -model.gravity();
  return a;
}

}  // namespace motid::internal
