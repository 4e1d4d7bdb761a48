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
  X_rel.assign(n, Cmtm());
}

}  // namespace motid
