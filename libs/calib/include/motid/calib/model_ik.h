// Inverse kinematics on a given model (no calibration), with OpenSim's IK semantics: weighted
// marker tasks, coordinate tasks, locked coordinates held at their defaults, clamped coordinates
// kept in their range. Works on any Model, coupled joints included (docs/osim.md).
#pragma once

#include <string>
#include <vector>

#include "motid/io/marker_trajectories.h"
#include "motid/io/time_table.h"
#include "motid/model/model.h"
#include "motid/model/osim.h"
#include "motid/model/osim_ik_setup.h"
#include "motid/spatial/types.h"

namespace motid {

/// The problem of one trial: per frame
///   min_q  sum_m w_m |x_m(q) - y_m|^2 + sum_t w_t (q_t - value_t)^2
/// over the free coordinates (not locked), lower <= q <= upper for clamped ones, over the markers
/// observed in the frame.
struct ModelIkProblem {
  const Model* model = nullptr;           ///< not owned: the OsimModel given to MakeModelIkProblem
  std::vector<std::string> marker_names;  ///< the weighted markers (w > 0) found in the model
  std::vector<int> marker_link;
  std::vector<Vector3> marker_location;  ///< in the link frame [m]
  VectorX marker_weight;
  struct Task {
    int coordinate;
    double value, weight;
  };
  std::vector<Task> tasks;
  VectorX lower, upper;      ///< nv, infinite where not clamped
  std::vector<bool> locked;  ///< nv
  VectorX start;             ///< nv, the defaults (locked coordinates stay there)
};

/// From a model read by ReadOsim and an IK setup. Marker tasks with apply = false or weight 0
/// are left out; tasks naming no marker or coordinate of the model throw motid::Error.
/// Coordinate tasks "from_file" are not supported (an error).
ModelIkProblem MakeModelIkProblem(const OsimModel& model, const OsimIkSetup& setup);

struct ModelIkOptions {
  int max_iterations = 100;
  double step_tolerance = 1e-10;  ///< inf-norm of the step [rad or m]
};

struct ModelIkResult {
  VectorX time;
  MatrixX q;           ///< F x nv
  VectorX marker_rms;  ///< F, root mean square of the weighted markers' distances [m]
  VectorX marker_max;  ///< F, largest distance [m]
  /// F x M, the distance of each weighted marker (ModelIkProblem::marker_names) to its
  /// measurement [m]; NaN where the marker is not observed in the frame.
  MatrixX marker_error;
  Eigen::VectorXi iterations;  ///< F, Levenberg-Marquardt iterations of each frame
};

/// Solves the frames of `markers` with time in [t0, t1] (labels matched to marker names),
/// each from the previous solution (the first from ModelIkProblem::start) by Levenberg-Marquardt
/// with analytical marker Jacobians.
ModelIkResult SolveModelIk(const ModelIkProblem& problem, const MarkerTrajectories& markers,
                           double t0, double t1, const ModelIkOptions& options = {});

/// The solution as OpenSim writes IK results: a "Coordinates" table with the model's coordinate
/// names, angles in degrees (inDegrees=yes), lengths in metres; write it with
/// WriteOpenSimTable() as a .mot.
TimeTable IkCoordinatesTable(const OsimModel& model, const ModelIkResult& result);

}  // namespace motid
