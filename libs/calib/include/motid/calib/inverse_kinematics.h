// Marker-based inverse kinematics of a Skeleton: weighted least squares over the joint
// coordinates of each frame, with coordinate tasks, joint-limit bounds and an optional robust
// loss, warm-started from the previous frame and run in parallel over chunks of frames.
#pragma once

#include <functional>

#include <string>
#include <vector>

#include <Eigen/Core>

#include "motid/calib/skeleton.h"
#include "motid/spatial/types.h"

namespace motid {

/// A soft task on one coordinate, the residual sqrt(weight) (q_c - value) (as OpenSim's
/// coordinate tasks; e.g. a subtalar joint held near 0).
struct CoordinateTask {
  int coordinate = 0;
  double value = 0.0;   ///< [rad or m]
  double weight = 1.0;  ///< [1/rad^2 relative to marker weights in 1/m^2]
};

/// The least-squares objective of one frame:
///   sum_m w_m rho(|x_m(q) - y_m|^2) + sum_tasks w (q_c - value)^2,  lower <= q <= upper,
/// over the markers observed in the frame (y_m finite), with rho(s) = s or, with a robust
/// scale c > 0, the Cauchy loss c^2 log(1 + s / c^2).
struct IkObjective {
  VectorX marker_weights;  ///< per marker of the skeleton, >= 0 (0: not fitted)
  std::vector<CoordinateTask> tasks;
  VectorX lower, upper;       ///< per coordinate (nv), may be infinite
  double robust_scale = 0.0;  ///< Cauchy scale c [m]; 0: plain least squares

  /// Weights 1, no tasks, bounds from the model's joint limits.
  static IkObjective FromModel(const Skeleton& skeleton);
  /// Throws motid::Error naming the field if sizes or values are invalid.
  void Validate(const Skeleton& skeleton) const;
};

struct IkOptions {
  int max_iterations = 50;
  double step_tolerance = 1e-9;  ///< stop when the step is below this (inf-norm) [rad or m]
  int chunk_frames = 32;         ///< frames solved in sequence per chunk; chunks run in parallel
  int threads = 1;               ///< worker threads (0: all cores)
  /// A body is reported in a frame when fewer markers on it and its descendants are observed
  /// than min(this, the number of weighted markers there).
  int min_markers_per_body = 3;
  /// Called after every frame with (frames done, frames in all), possibly from several threads
  /// at once; may be empty.
  std::function<void(int, int)> progress;
};

/// Per frame and marker results of a trial.
struct IkResult {
  MatrixX q;     ///< F x nv joint coordinates
  VectorX cost;  ///< F, the objective at the solution
  Eigen::VectorXi iterations;
  MatrixX marker_error;  ///< F x M distances |x_m - y_m| [m], NaN where missing or not fitted
  /// Per frame, the names of the bodies with too few observed markers (empty when none).
  std::vector<std::vector<std::string>> underdetermined_bodies;
};

/// Coordinates that put the skeleton's root where the observed markers are: a free root gets
/// the rigid transform that best maps the model markers at q = 0 onto `measured` (Kabsch, over
/// the weighted observed markers); all other coordinates are 0 (or their bound nearest 0).
VectorX InitialPose(const Skeleton& skeleton, const SkeletonGeometry& geometry,
                    const IkObjective& objective, const Eigen::Ref<const VectorX>& measured);

/// Solves one frame from `q` (in: the start, out: the solution) by Levenberg-Marquardt with the
/// analytical marker Jacobians, bounds by an active set. `measured` is 3M (NaN = missing).
/// @return the objective at the solution; `iterations` receives the number of iterations.
double SolveIkFrame(const Skeleton& skeleton, const SkeletonGeometry& geometry,
                    const IkObjective& objective, const IkOptions& options,
                    const Eigen::Ref<const VectorX>& measured, SkeletonWorkspace* workspace,
                    VectorX* q, int* iterations = nullptr);

/// Every frame of `measured` (F x 3M, markers in skeleton order, NaN = missing): each chunk
/// starts from InitialPose() refined by SolveIkFrame(), later frames from the previous one.
/// Throws motid::Error for inconsistent sizes.
IkResult SolveIkTrial(const Skeleton& skeleton, const SkeletonGeometry& geometry,
                      const IkObjective& objective, const IkOptions& options,
                      const MatrixX& measured);

}  // namespace motid
