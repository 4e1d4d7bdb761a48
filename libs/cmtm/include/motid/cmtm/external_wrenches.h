// Inverse dynamics with external loads: forces and couples that the environment applies to links
// (ground reaction forces measured by force plates, loads carried by the robot).
#pragma once

#include <span>

#include <Eigen/Core>

#include "motid/cmtm/data.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace motid {

/// A load applied to `link` by its environment, given in the world frame: the force [N] acts at
/// the world point `point` [m]; `moment` [N m] is a pure couple added to it.
struct ExternalWrench {
  int link = -1;
  Vector3 force = Vector3::Zero();
  Vector3 point = Vector3::Zero();
  Vector3 moment = Vector3::Zero();
};

/// Joint torques tau (nv) for q, qd, qdd with the external wrenches applied: the torques that,
/// together with the wrenches and gravity, produce the motion, i.e. ID(q, qd, qdd) minus
/// J(q)^T w summed over the wrenches (J the world-frame Jacobian of each wrench's link at its
/// point). A free root joint's entry is the residual wrench that the motion still needs from
/// outside, in the root link frame (docs/dynamics.md). Fills world poses (data->pose) too.
/// Allocation-free.
const VectorX& ComputeInverseDynamics(const Model& model, const Eigen::Ref<const VectorX>& q,
                                      const Eigen::Ref<const VectorX>& qd,
                                      const Eigen::Ref<const VectorX>& qdd,
                                      std::span<const ExternalWrench> wrenches, Data* data);

}  // namespace motid
