// Ground reactions measured by the force plates of a C3D file as external loads of a model: each
// plate's force applied at its centre of pressure with its free moment, on the body the plate is
// assigned to, given or found from the motion.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "motid/dynamics/external_loads.h"
#include "motid/io/force_plates.h"
#include "motid/io/time_table.h"
#include "motid/model/model.h"

namespace motid {

/// The loads of plates 1..P as an ExternalLoadsSpec over the table TimeTableOfForcePlates()
/// writes with ForcePlatePoint::kCop in metres (identifiers f<k>_, p<k>_, m<k>_, all in ground),
/// plate k applied to bodies[k - 1]; an empty body leaves the plate out.
/// @throws motid::Error if the sizes differ.
ExternalLoadsSpec PlateLoadsSpec(const std::vector<std::string>& bodies, int num_plates);

/// Choices for AssignPlatesToBodies().
struct PlateAssignmentOptions {
  /// A sample is in contact when the plate's normal force exceeds this [N] and also
  /// `contact_fraction` of the plate's peak normal force (plates often read tens of newtons
  /// unloaded).
  double contact_threshold = 20.0;
  double contact_fraction = 0.2;
  /// [m] a body farther than this from the centre of pressure (mean over the contact) is not
  /// taken; a plate with no body that near is left unassigned (an empty name).
  double max_distance = 0.25;
};

/// For each plate, the candidate body (by link name; its origin and, if given, points fixed in
/// it) nearest the centre of pressure during contact, averaged over the contact samples.
/// `link_points[i]` are more points in candidate i's frame besides its origin (e.g. where the
/// toes join a calcaneus); missing entries mean the origin alone. `world_poses(t)` returns the
/// world poses of the model at time t. Plates without contact stay unassigned.
/// @throws motid::Error on an unknown candidate body.
std::vector<std::string> AssignPlatesToBodies(
    const Model& model, const ForcePlateData& plates, const std::vector<std::string>& candidates,
    const std::vector<std::vector<Vector3>>& link_points,
    const std::function<void(double, std::vector<Transform>*)>& world_poses,
    const PlateAssignmentOptions& options = {});

}  // namespace motid
