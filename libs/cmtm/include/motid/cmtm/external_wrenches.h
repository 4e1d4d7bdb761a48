// Inverse dynamics with external loads: forces and couples that the environment applies to links
// (ground reaction forces measured by force plates, loads carried by the robot).
#pragma once

#include <span>

#include <Eigen/Core>

#include "motid/cmtm/data.h"
#include "motid/cmtm/jacobians.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace motid {

/// A load applied to `link` by its environment: the force [N] acts at `point` [m]; `moment`
/// [N m] is a pure couple added to it. With in_link_frame false all three are in the world frame
/// and stay fixed there when the body moves (a force plate's reaction at its centre of pressure);
/// with it true they are in the link's frame and move with it (a load carried by the body).
struct ExternalWrench {
  int link = -1;
  Vector3 force = Vector3::Zero();
  Vector3 point = Vector3::Zero();
  Vector3 moment = Vector3::Zero();
  bool in_link_frame = false;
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

/// Adds to `dtau_dq` (nv x nv: the q block of GetTorqueJacobian(), whose terms leave external
/// loads out) the derivative of the wrenches' share of the torques, -sum J(q)^T w, with respect
/// to the coordinates q (kCoordinates) or the tangent variations theta (kTangent), so that the
/// sum is the exact q block of the Jacobian of ComputeInverseDynamics() with these wrenches
/// (their share does not depend on qd or qdd). `data` must hold ComputeJacobianTerms() at the
/// same q. O(nv depth); allocates an nv x nv scratch only in coordinates with spherical or free
/// joints.
void AddExternalWrenchTorqueJacobian(const Model& model, const Data& data,
                                     std::span<const ExternalWrench> wrenches,
                                     JacobianVariables vars, Eigen::Ref<MatrixX> dtau_dq);

}  // namespace motid
