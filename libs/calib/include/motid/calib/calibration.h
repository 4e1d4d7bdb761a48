// Simultaneous estimation of a skeleton's geometry and the joint coordinates of many frames from
// marker positions (Ayusawa, Ikegami & Nakamura 2014, the paper's reference [2]): one sparse
// nonlinear least-squares problem solved with Ceres, with analytical Jacobians.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "motid/calib/inverse_kinematics.h"
#include "motid/calib/skeleton.h"
#include "motid/spatial/types.h"

namespace motid {

struct CalibrationOptions {
  /// The free geometric parameters g (their bounds and priors included).
  std::vector<GeometryParameter> parameters;
  /// Marker weights, coordinate tasks and coordinate bounds; the same in every frame. The robust
  /// loss, if any, applies per marker.
  IkObjective objective;
  /// Optional F x M marker weights per frame (e.g. a static trial and motion frames weighted
  /// differently), replacing objective.marker_weights; empty: the same weights in every frame.
  MatrixX frame_marker_weights;
  /// Standard deviation of a marker coordinate of weight 1 [m]: the priors enter the objective
  /// as (marker_noise (g_k - nominal_k) / sigma_k)^2, i.e. in units of squared marker error.
  double marker_noise = 0.01;
  int max_iterations = 200;
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-12;
  double parameter_tolerance = 1e-12;
  int threads = 1;
  /// Called after every iteration with (iteration, max_iterations, Ceres' cost); may be empty.
  std::function<void(int, int, double)> progress;

  /// False, with the reason in `why`, for inconsistent sizes, bounds or priors.
  bool IsValid(const Skeleton& skeleton, std::string* why) const;
};

struct CalibrationResult {
  SkeletonGeometry geometry;  ///< the calibrated geometry
  VectorX g;                  ///< values of the free parameters
  MatrixX q;                  ///< F x nv coordinates of the calibration frames
  double initial_cost = 0.0;  ///< Ceres' cost (half the objective) at the start
  double final_cost = 0.0;
  int iterations = 0;
  bool converged = false;
  std::string report;  ///< Ceres' one-line summary
};

/// Minimises, over g and the coordinates q_f of every frame f of `measured` (F x 3M, markers in
/// skeleton order, NaN = missing),
///   sum_f IK objective_f(q_f; geometry(g)) + sum_k (marker_noise (g_k - nominal_k) / sigma_k)^2
/// subject to the bounds of g and q, starting from `base` geometry and `q_start` (F x nv).
/// The Schur complement eliminates the frames' coordinates (DENSE_SCHUR).
/// Throws motid::Error for invalid options or sizes.
CalibrationResult Calibrate(const Skeleton& skeleton, const SkeletonGeometry& base,
                            const MatrixX& measured, const MatrixX& q_start,
                            const CalibrationOptions& options);

/// The marker residual of one frame as a function of (q, g), for tests of its Jacobians:
/// sqrt(w_m) (x_m - y_m) for the observed weighted markers then the coordinate tasks, and the
/// analytical Jacobians (rows as the residual; columns q then g).
void EvaluateFrameResidual(const Skeleton& skeleton, const SkeletonGeometry& base,
                           const CalibrationOptions& options,
                           const Eigen::Ref<const VectorX>& measured, const VectorX& q,
                           const VectorX& g, VectorX* residual, MatrixX* J_q, MatrixX* J_g);

}  // namespace motid
