// Names of a model's coordinates, for table columns, reports and messages.
#pragma once

#include <string>
#include <vector>

#include "motid/model/model.h"

namespace motid {

/// One name per coordinate, in the order of q (nv names): the names the model file gave them
/// (Link::coordinate_names: OpenSim's coordinates), else the joint's name for a 1-DOF joint and
/// "<joint>[k]" for coordinate k of a spherical or free joint.
std::vector<std::string> CoordinateNames(const Model& model);

}  // namespace motid
