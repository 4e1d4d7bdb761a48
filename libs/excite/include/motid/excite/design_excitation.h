// Exciting-trajectory design from a model, end to end: the base parameters of the model, the
// trajectory (finite Fourier series or clamped B-spline) resting at the start posture, the
// criterion on its grid, the joint limits and workspace terms, the multi-start design of
// design.h, a check of the analytic gradient against central differences, and the designed and
// baseline trajectories sampled at the output rate (docs/excitation.md).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "motid/bspline/joint_trajectory.h"
#include "motid/excite/criterion.h"
#include "motid/excite/design.h"
#include "motid/ident/base_parameters.h"
#include "motid/ident/regressor.h"
#include "motid/model/model.h"
#include "motid/motion/terms.h"

namespace motid {

enum class ExcitationTrajectoryKind { kFourier, kBSpline };

/// "fourier", "bspline".
const char* ExcitationTrajectoryName(ExcitationTrajectoryKind kind);

struct ExcitationTrajectoryOptions {
  ExcitationTrajectoryKind kind = ExcitationTrajectoryKind::kFourier;
  double duration = 10.0;          ///< [s]
  VectorX start_position;          ///< nv; the trajectory rests there at both ends
  int harmonics = 5;               ///< kFourier
  double base_frequency_hz = 0.0;  ///< kFourier; 0: 1 / duration
  int degree = 4;                  ///< kBSpline
  double spacing = 0.5;            ///< kBSpline knot spacing [s]; duration / spacing must be whole
};

struct DesignExcitationOptions {
  RegressorOptions regressor;
  CriterionOptions criterion;
  ExcitationTrajectoryOptions trajectory;
  /// Joint limits (nv each, infinite entries add no term; see JointLimitTerms()).
  VectorX q_lower, q_upper, qd_max, qdd_max, tau_max;
  std::vector<Term> extra_terms;  ///< workspace boxes, point distances
  double criterion_rate_hz = 10.0;
  double penalty_rate_hz = 20.0;
  double check_rate_hz = 200.0;
  double output_rate_hz = 100.0;
  /// The multi-start design; its progress callback sees every iteration.
  ExcitationDesignOptions design;
  /// Called with progress lines (the sizes of the problem, the result); may be empty.
  std::function<void(const std::string&)> progress;
  /// False with a reason in `error` if an option is out of range.
  bool IsValid(std::string* error) const;
};

/// The analytic gradient of the criterion against central differences at the design.
struct ExcitationGradientCheck {
  double analytic_s = 0.0, finite_difference_s = 0.0;
  double max_relative_difference = 0.0;  ///< |g - g_fd|_inf / |g_fd|_inf
};

struct DesignExcitationResult {
  BaseParameters base;
  std::shared_ptr<const JointTrajectory> trajectory;
  ExcitationDesign design;
  VectorX criterion_times, check_times, output_times;
  int num_limit_terms = 0;
  ExcitationGradientCheck gradient;
  /// The designed and the baseline trajectories at output_times (samples x nv).
  MatrixX q, qd, qdd, tau, baseline_q, baseline_qd, baseline_qdd, baseline_tau;
  CriterionValue value_at_output_rate;  ///< the criterion of the design on output_times
  /// Every limit term of the design on check_times.
  std::vector<std::string> limit_names;
  std::vector<TermReport> limits;
  double wall_time_s = 0.0;
};

/// Designs an exciting trajectory for `model` (1-DOF joints). Throws motid::Error on invalid
/// options or an infeasible start posture.
DesignExcitationResult DesignExcitation(const Model& model, const DesignExcitationOptions& options);

}  // namespace motid
