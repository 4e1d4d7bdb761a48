// Finite Fourier series joint trajectories (Swevers et al., periodic excitation for robot
// identification), optionally at rest at both ends, affine in their parameters.
#pragma once

#include <numbers>
#include <string>

#include <Eigen/Core>

#include "motid/bspline/joint_trajectory.h"
#include "motid/spatial/types.h"

namespace motid {

/// q_j(t) = q0_j + sum_{l=1..L} a_jl / (w_f l) sin(w_f l tau) - b_jl / (w_f l) cos(w_f l tau),
/// tau = t - t_start, with the same base frequency w_f and number of harmonics L for every joint.
/// Then qd_j = sum a_jl cos(w_f l tau) + b_jl sin(w_f l tau) and
/// qdd_j = sum w_f l (-a_jl sin(w_f l tau) + b_jl cos(w_f l tau)).
struct FourierOptions {
  /// Number of joint coordinates.
  int dof = 1;
  /// L >= 1 (with rest_at_ends see IsValid).
  int num_harmonics = 5;
  /// w_f [rad/s] > 0; the default is 0.1 Hz.
  double base_frequency = 0.2 * std::numbers::pi;
  /// Time span [s], t_end > t_start; the default is one base period 2 pi / w_f.
  double t_start = 0.0;
  double t_end = 10.0;
  /// If true: qd = qdd = 0 at t_start and at t_end and q(t_start) = start_position.
  bool rest_at_ends = false;
  /// dof [rad or m]; required when rest_at_ends.
  VectorX start_position;

  /// True if valid; otherwise false with the reason in *error. With rest_at_ends, a span of a
  /// whole number of base periods (to 1e-13 relative) needs L >= 2, since its end conditions
  /// repeat the start ones; any other span needs L >= 3.
  bool IsValid(std::string* error) const;
};

/// Parameters (joint-major, npj per joint):
///  - free (rest_at_ends = false): npj = 2L + 1, joint j's block is [q0_j, a_j1 .. a_jL,
///    b_j1 .. b_jL], the Swevers coefficients themselves. No anchors.
///  - rest_at_ends: the coefficients c_j = [a_j1 .. a_jL, b_j1 .. b_jL] are restricted to the
///    subspace where qd and qdd vanish at both ends, c_j = N z_j with N (2L x npj) an orthonormal
///    basis of that subspace (null_space_basis()), and q0_j = start_position_j +
///    sum_l b_jl / (w_f l) so that q_j(t_start) = start_position_j. Joint j's block is z_j, with
///    npj = 2L - 2 for a whole number of periods, 2L - 4 otherwise. q(t_end) is free (it equals
///    the start position for a whole number of periods). One anchor: start_position.
/// Either way q, qd, qdd are affine in the parameters and the conditions hold for every value.
class FourierTrajectory final : public JointTrajectory {
 public:
  /// Throws motid::Error with the reason if !options.IsValid().
  explicit FourierTrajectory(const FourierOptions& options);

  int num_harmonics() const { return num_harmonics_; }
  double base_frequency() const { return base_frequency_; }
  bool rest_at_ends() const { return rest_at_ends_; }
  /// True if the span is a whole number of base periods.
  bool periodic_span() const { return periodic_span_; }
  /// N: 2L x npj (rest_at_ends), or empty.
  const MatrixX& null_space_basis() const { return null_space_; }

  void ComputeSampleWeights(double t, SampleWeights* w) const override;

  /// Swevers coefficients, dof x (2L + 1), row j = [q0_j, a_j1 .. a_jL, b_j1 .. b_jL].
  MatrixX Coefficients(const Eigen::Ref<const VectorX>& params) const;
  /// Parameters from Swevers coefficients (dof x (2L + 1)). With rest_at_ends the (a, b) are
  /// projected onto the rest subspace (z_j = N^T c_j) and q0 is ignored, so this inverts
  /// Coefficients() for coefficients that satisfy the rest conditions.
  VectorX ParametersFromCoefficients(const Eigen::Ref<const MatrixX>& coefficients) const;

 private:
  int num_harmonics_;
  double base_frequency_;
  bool rest_at_ends_;
  bool periodic_span_;
  MatrixX null_space_;
};

}  // namespace motid
