#include "motid/cmtm/data.h"

namespace motid {

Data::Data(const Model& model) {
  const int n = model.num_links();
  pose.assign(n, Transform());
  pose_rel.assign(n, Transform());
  v.assign(n, Vector6::Zero());
  vdot.assign(n, Vector6::Zero());
  v_rel.assign(n, Vector6::Zero());
  vdot_rel.assign(n, Vector6::Zero());
  psi = VectorX::Zero(model.nv());
  psidot = VectorX::Zero(model.nv());
  f.assign(n, Vector6::Zero());
  f_joint.assign(n, Vector6::Zero());
  tau = VectorX::Zero(model.nv());
  X.assign(n, Cmtm());
  const int nv = model.nv();
  V.assign(n, Vector6::Zero());
  W.assign(n, Vector6::Zero());
  SY = MatrixX::Zero(12, nv);
  TU = MatrixX::Zero(12, nv);
  M_world.assign(n, SpatialInertia());
  Mc_world.assign(n, SpatialInertia());
  Psym_world.assign(n, Matrix6::Zero());
  hc_world.assign(n, Vector6::Zero());
  f_joint_world.assign(n, Vector6::Zero());
  BA = MatrixX::Zero(nv, 12);
  F = MatrixX::Zero(6, 3 * nv);
  subtree_ba.assign(n, Eigen::Matrix<double, 12, 1>::Zero());
  path_s.assign(n, Vector6::Zero());
  Q.resize(n);
  for (int i = 0; i < n; ++i) Q[i].setIdentity(3 * model.link(i).nv, 3 * model.link(i).nv);

  X_rel.assign(n, Cmtm());
}

}  // namespace motid
