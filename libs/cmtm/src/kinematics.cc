#include "motid/cmtm/kinematics.h"

#include "kinematic_pass.h"

namespace motid {

void ComputeForwardKinematics(const Model& model, const Eigen::Ref<const VectorX>& q, Data* data) {
  assert(q.size() == model.nv());
  CheckDataIsFor(model, *data);
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& L = model.link(i);
    internal::RelativePose(model, i, q.data() + L.idx_v, &data->pose_rel[i]);
    data->pose[i] = L.parent < 0 ? data->pose_rel[i] : data->pose[L.parent] * data->pose_rel[i];
  }
}

void ComputeForwardKinematics(const Model& model, const Eigen::Ref<const VectorX>& q,
                              const Eigen::Ref<const VectorX>& qd,
                              const Eigen::Ref<const VectorX>& qdd, Data* data) {
  assert(q.size() == model.nv() && qd.size() == model.nv() && qdd.size() == model.nv());
  CheckDataIsFor(model, *data);
  internal::ForwardPass<true, false>(model, q.data(), qd.data(), qdd.data(), Vector6::Zero(), data);
  data->gravity_in_vdot = false;
}

void ComputeForwardKinematicsByCmtm(const Model& model, const Eigen::Ref<const VectorX>& q,
                                    const Eigen::Ref<const VectorX>& qd,
                                    const Eigen::Ref<const VectorX>& qdd, Data* data) {
  assert(q.size() == model.nv() && qd.size() == model.nv() && qdd.size() == model.nv());
  CheckDataIsFor(model, *data);
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& L = model.link(i);
    const int iv = L.idx_v;
    internal::RelativePose(model, i, q.data() + iv, &data->pose_rel[i]);
    if (model.joint_type(i) == JointType::kCoupled) {
      internal::SetCoupledJointMotion(model, i, q.data(), qd.data(), qdd.data(), data);
    } else {
      ComputeJointVelocity(L.joint, q.data() + iv, qd.data() + iv, qdd.data() + iv,
                           data->psi.data() + iv, data->psidot.data() + iv);
      data->v_rel[i] = internal::ApplyK(model, i, data->psi.data() + iv);
      data->vdot_rel[i] = internal::ApplyK(model, i, data->psidot.data() + iv);
    }
    // X_i^{p(i)} = X(A_i^{p(i)}, K psi, K psidot); X_i = X_{p(i)} X_i^{p(i)} (Eq. 40)
    data->X_rel[i] = Cmtm::FromMotion(data->pose_rel[i], data->v_rel[i], data->vdot_rel[i]);
    data->X[i] = L.parent < 0 ? data->X_rel[i] : data->X[L.parent] * data->X_rel[i];
    data->pose[i] = data->X[i].pose();
    data->v[i] = data->X[i].velocity();
    data->vdot[i] = data->X[i].acceleration();
  }
  data->gravity_in_vdot = false;
}

WorldMotion GetWorldMotion(const Data& data, int link) {
  const Transform& A = data.pose[link];
  const Vector6& v = data.v[link];
  const Vector6& a = data.vdot[link];
  WorldMotion w;
  w.position = A.p;
  w.rotation = A.R;
  w.linear_velocity = A.R * v.head<3>();
  w.angular_velocity = A.R * v.tail<3>();
  w.linear_acceleration = A.R * (a.head<3>() + v.tail<3>().cross(v.head<3>()));
  w.angular_acceleration = A.R * a.tail<3>();
  return w;
}

}  // namespace motid
