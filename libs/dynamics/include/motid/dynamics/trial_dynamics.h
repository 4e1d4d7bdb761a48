// Joint moments of a measured trial: inverse dynamics over time from sampled coordinates and
// external loads, processed as OpenSim's inverse-dynamics tool does (docs/dynamics.md), with the
// joint powers and the residual wrench at the root.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "motid/dynamics/external_loads.h"
#include "motid/io/time_table.h"
#include "motid/model/model.h"

namespace motid {

/// Choices for ComputeTrialDynamics().
struct TrialDynamicsOptions {
  /// [Hz] low-pass cut-off of the coordinates; negative: no filtering.
  double cutoff_hz = 6.0;
  /// [s] time range; samples from the last one at or before `start_time` to the last one at or
  /// before `end_time` are computed (OpenSim's choice of frames).
  double start_time = -std::numeric_limits<double>::infinity();
  double end_time = std::numeric_limits<double>::infinity();
  /// Called every frame with (frames done, frames in all); may be empty.
  std::function<void(int, int)> progress;

  bool IsValid(std::string* error) const;
};

/// The model's coordinates as a table names them.
struct ModelCoordinates {
  std::vector<std::string> names;  ///< nv names, in q order
  VectorX default_q;               ///< used for coordinates the table lacks
};

/// Results over T frames and nv coordinates. Angles in radians, lengths in metres.
struct TrialDynamicsResult {
  VectorX time;                               ///< T
  std::vector<std::string> coordinate_names;  ///< nv
  std::vector<bool> rotational;               ///< nv: the coordinate turns its joint
  MatrixX q, qd, qdd;                         ///< T x nv
  MatrixX generalized_forces;                 ///< T x nv, [N m] rotational, [N] translational
  MatrixX powers;                             ///< T x nv, generalized force times qd [W]
  /// T x 3 the wrench the root joint must supply from outside, in world axes: force [N] and
  /// moment [N m] about the root link's origin (zero when the external loads explain the motion).
  Eigen::MatrixX3d residual_force, residual_moment;
  std::vector<std::string> missing_coordinates;  ///< model coordinates the table did not have

  /// OpenSim's column names: <coordinate>_moment or <coordinate>_force.
  std::vector<std::string> ForceLabels() const;
};

/// Whether coordinate `v` rotates the child of its joint (OpenSim's rotational motion type)
/// rather than only translating it, judged at `q`.
bool IsRotationalCoordinate(const Model& model, int v, const Eigen::Ref<const VectorX>& q);

/// Inverse dynamics of a trial. Columns of `coordinates` are matched to `names` by label; angles
/// in degrees when coordinates.in_degrees (rotational coordinates only). Rotation vectors of
/// spherical and free joints are made continuous first (r and r - 2 pi r/|r| are the same
/// rotation; files may switch between them near pi). `loads` may be null.
/// @throws motid::Error on bad options, a table with too few or non-uniform samples (when
/// filtering), a time range holding no sample, or non-finite data.
TrialDynamicsResult ComputeTrialDynamics(const Model& model, const ModelCoordinates& names,
                                         const TimeTable& coordinates, const ExternalLoads* loads,
                                         const TrialDynamicsOptions& options = {});

}  // namespace motid
