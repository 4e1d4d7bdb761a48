#include "motid/cmtm/inverse_dynamics.h"

#include "kinematic_pass.h"
#include "motid/spatial/inertia.h"

namespace motid {

const VectorX& ComputeInverseDynamics(const Model& model, const Eigen::Ref<const VectorX>& q,
                                      const Eigen::Ref<const VectorX>& qd,
                                      const Eigen::Ref<const VectorX>& qdd, Data* data) {
  assert(q.size() == model.nv() && qd.size() == model.nv() && qdd.size() == model.nv());
  Vector6 vdot0 = Vector6::Zero();
  vdot0.head<3>() = -model.gravity();
  internal::ForwardPass<false, true>(model, q.data(), qd.data(), qdd.data(), vdot0, data);
  data->gravity_in_vdot = true;
  for (int i = model.num_links() - 1; i >= 0; --i) {
    const Vector6& fj = data->f_joint[i];
    internal::ApplyKTranspose(model, i, fj, data->tau.data() + model.link(i).idx_v);  // Eq. 39
    const int p = model.parent(i);
    if (p >= 0) data->f_joint[p] += data->pose_rel[i].ActForce(fj);  // Eq. 38
  }
  return data->tau;
}

double ComputeKineticEnergy(const Model& model, const Data& data) {
  double e = 0.0;
  for (int i = 0; i < model.num_links(); ++i)
    e += 0.5 * data.v[i].dot(model.link(i).inertia * data.v[i]);
  return e;
}

}  // namespace motid
