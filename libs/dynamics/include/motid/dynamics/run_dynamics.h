// The `motid dynamics` pipeline: a model file, a coordinates file and the trial's external loads
// (an OpenSim ExternalLoads file, or the force plates of a C3D file) to joint moments, powers and
// root residuals. The command maps its config (or an OpenSim setup file) to a DynamicsRequest and
// writes the report; Python calls the same function.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "motid/dynamics/inverse_dynamics_setup.h"
#include "motid/dynamics/residual_reduction.h"
#include "motid/dynamics/trial_dynamics.h"
#include "motid/dynamics/trial_segments.h"
#include "motid/model/model.h"

namespace motid {

struct DynamicsRequest {
  std::filesystem::path model;        ///< .osim or .urdf
  std::filesystem::path coordinates;  ///< .mot, .sto or .csv (time column first)
  /// Whether angles are in degrees when the coordinates file does not say.
  std::optional<bool> coordinates_in_degrees;
  std::filesystem::path external_loads;  ///< an ExternalLoads XML file, or empty
  std::filesystem::path c3d;             ///< a C3D file whose force plates load the model, or empty
  /// With `c3d`: per plate, the body it loads; "auto" finds it (AssignPlatesToBodies among
  /// `foot_bodies`), "" leaves the plate out. Empty: every plate "auto".
  std::vector<std::string> plate_bodies;
  /// Candidates for "auto": each with the points where its child links join it.
  std::vector<std::string> foot_bodies = {"calcn_r", "calcn_l"};
  double plate_cop_threshold = 20.0;  ///< [N] below it a plate carries no load
  TrialDynamicsOptions trial;
  /// When set, the root residuals are then reduced by correcting the coordinates.
  std::optional<ResidualReductionOptions> reduce_residuals;
  /// When set, segment parameters are identified from the root rows (checked on a held-out part);
  /// the reduction then uses them.
  std::optional<TrialSegmentsOptions> segment_parameters;

  bool IsValid(std::string* error) const;
};

struct DynamicsReport {
  TrialDynamicsResult result;
  std::string model_format;               ///< "osim" or "urdf"
  std::vector<std::string> plate_bodies;  ///< per plate, the body it loaded ("" none)
  std::vector<std::string> notes;         ///< what was assumed, for stderr
  Eigen::Vector3d residual_force_rms = Eigen::Vector3d::Zero();   ///< [N] world x, y, z
  Eigen::Vector3d residual_moment_rms = Eigen::Vector3d::Zero();  ///< [N m]
  Eigen::Vector3d residual_force_peak = Eigen::Vector3d::Zero();  ///< max |.| per axis
  Eigen::Vector3d residual_moment_peak = Eigen::Vector3d::Zero();
  /// With request.reduce_residuals: the corrected trial (its before tables are the residuals
  /// above).
  std::optional<ResidualReductionResult> reduction;
  std::optional<TrialSegmentsReport> segments;  ///< with request.segment_parameters
};

/// The request an OpenSim *_Setup_InverseDynamics.xml describes (its paths already resolved).
DynamicsRequest RequestFromSetup(const InverseDynamicsSetup& setup);

/// Runs the request. @throws motid::Error (bad input) naming the file and field at fault.
DynamicsReport RunDynamics(const DynamicsRequest& request);

}  // namespace motid
