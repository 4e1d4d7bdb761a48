// OpenSim models (.osim): reading the kinematic tree, inertias, coordinates and markers
// (docs/osim.md).
//
// Bodies become links; each link's frame is its joint's child frame (the child offset frame of an
// OpenSim 4 joint, the body frame when it has none), and inertias and markers are expressed in it.
// CustomJoint, FreeJoint, BallJoint and UniversalJoint become CoupledJoints (OpenSim's coordinate
// conventions), PinJoint a RevoluteJoint about z, SliderJoint a PrismaticJoint along x, WeldJoint
// a FixedJoint. The model's coordinates keep OpenSim's names and units (radians, metres).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace motid {

/// One coordinate of an OpenSim model, in the model's q order.
struct OsimCoordinate {
  std::string name;
  int index = -1;  ///< in q
  double default_value = 0.0;
  double range_min = -1e300, range_max = 1e300;
  bool locked = false;
  bool clamped = false;
};

/// A marker fixed to a link, position in the link frame [m].
struct OsimMarker {
  std::string name;
  std::string link;
  Vector3 location = Vector3::Zero();
  bool fixed = false;
};

struct OsimModel {
  Model model;
  std::vector<OsimCoordinate> coordinates;  ///< one per entry of q
  std::vector<OsimMarker> markers;
  /// One line per ignored element kind (muscles, contact, controllers, ...).
  std::vector<std::string> ignored;
  int version = 0;  ///< the document's Version attribute
};

/// Reads an .osim file. Throws motid::Error naming the file, line and element at fault
/// (unsupported joint types and functions among them).
OsimModel ReadOsim(const std::filesystem::path& path);
/// The same from a document in memory; `display_name` stands for the file in messages.
OsimModel ParseOsim(const std::string& xml, const std::string& display_name);

/// The model as an OpenSim 4 document (Version 40000): bodies with their link frames as body
/// frames, one joint per link (CustomJoint for revolute, prismatic and coupled joints, WeldJoint
/// for fixed ones) keeping the coordinate names, defaults, ranges and flags, and the marker set.
/// Throws motid::Error for joints OpenSim cannot hold with the same coordinates (spherical and
/// free joints use rotation vectors) and for coupler-composed functions.
/// `coordinates` may be empty (names from the joints, as LoadModel gives for URDF).
std::string OsimString(const OsimModel& model);
/// OsimString written atomically to `path`.
void WriteOsim(const OsimModel& model, const std::filesystem::path& path);

/// Per coordinate of `model`, true if it is an angle (drives a rotation: revolute joints, the
/// rotation vectors of spherical and free joints, the rotation axes of coupled joints), false for
/// lengths. OpenSim writes the angles in degrees when a .mot says inDegrees=yes.
std::vector<bool> AngularCoordinates(const Model& model);

/// The coordinates' default values as a q vector.
VectorX DefaultCoordinates(const OsimModel& model);

}  // namespace motid
