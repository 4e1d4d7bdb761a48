#include "motid/cmtm/external_wrenches.h"

#include <cassert>

#include "kinematic_pass.h"

namespace motid {

const VectorX& ComputeInverseDynamics(const Model& model, const Eigen::Ref<const VectorX>& q,
                                      const Eigen::Ref<const VectorX>& qd,
                                      const Eigen::Ref<const VectorX>& qdd,
                                      std::span<const ExternalWrench> wrenches, Data* data) {
  assert(q.size() == model.nv() && qd.size() == model.nv() && qdd.size() == model.nv());
  internal::ForwardPass<true, true>(model, q.data(), qd.data(), qdd.data(),
                                    internal::GravityBaseAcceleration(model), data);
  data->gravity_in_vdot = true;
  for (const ExternalWrench& w : wrenches) {
    assert(w.link >= 0 && w.link < model.num_links());
    // The wrench about the world origin, then in the link frame: f_joint holds what the joint
    // must supply, so the environment's share is taken off.
    Vector6 world;
    world.head<3>() = w.force;
    world.tail<3>() = w.point.cross(w.force) + w.moment;
    data->f_joint[w.link] -= data->pose[w.link].ActInverseForce(world);
  }
  internal::BackwardForcePass(model, data);
  return data->tau;
}

}  // namespace motid
