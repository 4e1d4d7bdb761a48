// Axis labels of joint quantities with the unit of each coordinate: angles and torques for
// rotations, lengths and forces for translations.
#pragma once

#include <string>

#include "motid/model/model.h"

namespace motid {

enum class JointQuantity { kPosition, kVelocity, kAcceleration, kTorque };

/// True if coordinate `v` (0 <= v < nv) is a translation: a prismatic joint or the first three
/// coordinates of a free joint. Others (revolute, spherical, the free joint's rotation, coupled
/// joints) are angles.
bool IsTranslation(const Model& model, int v);

/// "position [rad]" / "position [m]", "velocity [rad/s]" / "velocity [m/s]", "acceleration
/// [rad/s^2]" / "acceleration [m/s^2]", "torque [N m]" / "force [N]" for coordinate `v`, as
/// AxisLabel() writes them. Throws motid::Error if v is out of range.
std::string JointQuantityLabel(const Model& model, int v, JointQuantity quantity);

}  // namespace motid
