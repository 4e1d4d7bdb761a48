#include "motid/cmtm/inverse_dynamics.h"

#include "kinematic_pass.h"
#include "motid/spatial/inertia.h"

namespace motid {

const VectorX& ComputeInverseDynamics(const Model& model, const Eigen::Ref<const VectorX>& q,
                                      const Eigen::Ref<const VectorX>& qd,
                                      const Eigen::Ref<const VectorX>& qdd, Data* data) {
  assert(q.size() == model.nv() && qd.size() == model.nv() && qdd.size() == model.nv());
  CheckDataIsFor(model, *data);
  internal::ForwardPass<false, true>(model, q.data(), qd.data(), qdd.data(),
                                     internal::GravityBaseAcceleration(model), data);
  data->gravity_in_vdot = true;
  internal::BackwardForcePass(model, data);
  return data->tau;
}

double ComputeKineticEnergy(const Model& model, const Data& data) {
  double e = 0.0;
  for (int i = 0; i < model.num_links(); ++i)
    e += 0.5 * data.v[i].dot(model.link(i).inertia * data.v[i]);
  return e;
}

}  // namespace motid
