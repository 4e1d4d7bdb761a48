// Identification of a floating-base tree from its base-link dynamics alone (Ayusawa, Venture &
// Nakamura, IJRR 2014): the 6 rows of the free root joint relate the inertial parameters to the
// external wrenches (force plates) without any joint torque (docs/identification.md).
#pragma once

#include <vector>

#include "motid/model/model.h"
#include "motid/spatial/transform.h"
#include "motid/spatial/types.h"

namespace motid {

/// One force-plate sample in the world frame: the force [N] and the moment [N m] about `point`
/// [m] that the ground applies to the body.
struct ForcePlateSample {
  Vector3 force = Vector3::Zero();
  Vector3 moment = Vector3::Zero();
  Vector3 point = Vector3::Zero();
};

/// The regressor rows of the free root joint (its 6 coordinates). Throws motid::Error unless
/// link 0 has a FreeJoint.
std::vector<int> FloatingBaseRows(const Model& model);

/// The sum of the plate wrenches as the 6-D wrench [force; moment] in the root link frame at its
/// origin, the quantity the base rows of the regressor predict (ComputeInverseDynamics's free-joint
/// entry): A_root^T [F; sum(point x F + moment)].
/// @param root_pose  A_0, the root link's pose in the world (e.g.
/// RegressorData::kinematics.pose[0]).
Vector6 BaseWrenchFromPlates(const Transform& root_pose,
                             const std::vector<ForcePlateSample>& plates);

}  // namespace motid
