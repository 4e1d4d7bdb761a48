// Residual reduction: the root residual wrench that inverse dynamics leaves on a measured trial
// (ComputeTrialDynamics) is driven towards zero by a smooth correction of the joint trajectories,
// a uniform B-spline dq(t) added to the processed coordinates, while the coordinates stay close to
// the measured ones (docs/dynamics.md, "Residual reduction"). A Ceres least-squares problem over
// the control points, with the exact Jacobian of each frame's root residual from the CMTM torque
// Jacobians (GetTorqueJacobianRows of the root joint and AddExternalWrenchTorqueJacobian) chained
// with the spline's weights (Eq. 2). Segment parameters may be identified from the same root rows
// first (segment_identification.h); this file adjusts the motion.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "motid/bspline/bspline_trajectory.h"
#include "motid/cmtm/data.h"
#include "motid/cmtm/external_wrenches.h"
#include "motid/model/model.h"

namespace motid {

struct ResidualReductionOptions {
  double knot_spacing = 0.05;  ///< [s] of the correction B-spline
  int degree = 3;              ///< of the correction B-spline
  /// Residual weights: a frame's residual force [N] is divided by force_scale, its moment [N m]
  /// by moment_scale; a coordinate change by angle_scale_deg [deg] (rotational coordinates) or
  /// translation_scale [m]. Equal scaled sizes weigh the same.
  double force_scale = 1.0;
  double moment_scale = 1.0;
  double angle_scale_deg = 0.5;
  double translation_scale = 0.005;
  /// Bounds on every control point of the correction (|dq| stays about as small).
  double max_angle_change_deg = 10.0;
  double max_translation_change = 0.05;  ///< [m]
  int max_iterations = 50;

  /// False, with the reason in `error` (if not null), for a value out of range.
  bool IsValid(std::string* error) const;
};

/// The trial to correct: T frames of processed coordinates and the external loads per frame.
struct ResidualReductionInput {
  VectorX time;                                    ///< T, increasing [s]
  MatrixX q, qd, qdd;                              ///< T x nv
  std::vector<std::vector<ExternalWrench>> loads;  ///< T
  std::vector<bool> rotational;                    ///< nv: angles (true) or lengths
};

struct ResidualReductionResult {
  MatrixX q, qd, qdd;  ///< T x nv, corrected
  /// T x 3, world axes: the root residual force [N] and moment [N m] about the root origin
  /// before and after (ComputeTrialDynamics's convention).
  Eigen::MatrixX3d force_before, moment_before, force_after, moment_after;
  VectorX change_rms, change_max;  ///< nv: |dq| over the frames [rad or m]
  int iterations = 0;
  bool converged = false;
  std::string message;  ///< the solver's brief report
};

/// The B-spline of the correction over [time(0), time(T-1)] (the span rounded up to whole
/// knots), with `dof` coordinates.
BSplineTrajectory CorrectionSpline(const VectorX& time, int dof,
                                   const ResidualReductionOptions& options);

/// One frame's weighted root residual r = S tau_root(x + dx(c)) (6: force / force_scale, moment
/// / moment_scale, in the root link frame) as a function of the correction's active control
/// points c: `active` is nv x width, column m the control points of basis weights.first + m.
class FrameRootResidual {
 public:
  FrameRootResidual(const Model& model, const Eigen::Ref<const VectorX>& q,
                    const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd,
                    std::vector<ExternalWrench> loads, SampleWeights weights,
                    const ResidualReductionOptions& options);

  const Model* model() const { return model_; }
  int width() const { return static_cast<int>(weights_.weights.rows()); }
  const SampleWeights& weights() const { return weights_; }

  /// r (6) and, if J is not null, dr/dc (6 x nv width, column m nv + j for coordinate j of
  /// basis first + m) from the CMTM torque Jacobians. `data` is the caller's workspace.
  void Evaluate(const Eigen::Ref<const MatrixX>& active, Vector6* r, MatrixX* J, Data* data) const;
  /// The same Jacobian by central differences of Evaluate (step h), for checks and benchmarks.
  void NumericJacobian(const Eigen::Ref<const MatrixX>& active, double h, MatrixX* J,
                       Data* data) const;

 private:
  const Model* model_;
  VectorX q_, qd_, qdd_;
  std::vector<ExternalWrench> loads_;
  SampleWeights weights_;
  Vector6 scale_;
  // Scratch for the Jacobian.
  mutable MatrixX root_rows_, dtau_dq_;
  mutable VectorX x_q_, x_qd_, x_qdd_;
};

/// Reduces the root residuals of `input`. @throws motid::Error on bad options or sizes.
ResidualReductionResult ReduceResiduals(const Model& model, const ResidualReductionInput& input,
                                        const ResidualReductionOptions& options = {});

}  // namespace motid
