#include "motid/cmtm/data.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace motid {

Data::Data(const Model& model) : model_id_(model.id()) {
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
  ST = MatrixX::Zero(nv, 6);
  M_world.assign(n, SpatialInertia());
  Mc_world.assign(n, SpatialInertia());
  Mcdot_world.assign(n, SpatialInertia());
  hc_world.assign(n, Vector6::Zero());
  f_joint_world.assign(n, Vector6::Zero());
  BA = MatrixX::Zero(nv, 12);
  F = MatrixX::Zero(6, 3 * nv);
  subtree_ba.assign(n, Eigen::Matrix<double, 12, 1>::Zero());
  path_s.assign(n, Vector6::Zero());
  Q.resize(n);
  for (int i = 0; i < n; ++i) Q[i].setIdentity(3 * model.link(i).nv, 3 * model.link(i).nv);
  for (int i = 0; i < n; ++i) {
    const JointType type = model.joint_type(i);
    if (type == JointType::kSpherical || type == JointType::kFree) mapped_links.push_back(i);
  }
  map_scratch = MatrixX::Zero(std::max(18, nv), 18);
  coupled_index.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    if (model.joint_type(i) != JointType::kCoupled) continue;
    coupled_index[i] = static_cast<int>(coupled_links.size());
    coupled_links.push_back(i);
  }
  coupled.resize(coupled_links.size());
  coupled_dtau_dq.assign(coupled_links.size(), Matrix6::Zero());

  X_rel.assign(n, Cmtm());
}

namespace internal {

void AbortOnDataOfAnotherModel(const Model& model, const Data& data) {
  std::fprintf(stderr,
               "motid: Data made for another Model (Data of model id %llu used with model '%s', "
               "id %llu): make one Data per Model\n",
               static_cast<unsigned long long>(data.model_id()), model.name().c_str(),
               static_cast<unsigned long long>(model.id()));
  std::abort();
}

}  // namespace internal
}  // namespace motid
