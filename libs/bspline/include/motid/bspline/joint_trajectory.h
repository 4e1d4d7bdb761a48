// The common interface of parameterized joint trajectories q(a, t) (paper Sec. II, Eq. 2): each
// joint coordinate and its first two time derivatives are affine in the parameters a, so
// dx/da (x = [q; qd; qdd]) is exact and does not depend on a.
#pragma once

#include <Eigen/Core>

#include "motid/spatial/types.h"

namespace motid {

/// Weights of one time instant, shared by all joints. With npj = parameters_per_joint(), the block
/// a_j = params[j * npj, (j + 1) * npj) of joint j, and P = anchor_values() (dof x num_anchors):
///   q_j(t)   = weights.col(0) . a_j.segment(first, width) + anchors.col(0) . P.row(j)
///   qd_j(t)  = weights.col(1) . ...                       + anchors.col(1) . P.row(j)
///   qdd_j(t) = weights.col(2) . ...                       + anchors.col(2) . P.row(j)
/// so d(q_j, qd_j, qdd_j)/d params[j * npj + first + m] = weights.row(m), m < width, and every
/// other derivative (other parameters of joint j, parameters of other joints) is zero (Eq. 2's
/// dx/da).
struct SampleWeights {
  /// First parameter index inside a joint block.
  int first = 0;
  /// width x 3, columns q, qd, qdd (units 1, 1/s, 1/s^2).
  Eigen::Matrix<double, Eigen::Dynamic, 3> weights;
  /// num_anchors x 3, columns q, qd, qdd.
  Eigen::Matrix<double, Eigen::Dynamic, 3> anchors;
};

/// A trajectory of `dof` joint coordinates on [t_start, t_end], affine in a parameter vector.
///
/// Parameter layout (both kinds): joint-major. Joint j owns the contiguous block
/// params[j * parameters_per_joint(), (j + 1) * parameters_per_joint()); its meaning is stated by
/// the concrete class (B-spline control points, Fourier coefficients).
///
/// Fixed values (clamped end positions, a rest posture) are not parameters: they are the anchor
/// values, dof x num_anchors, given at construction.
///
/// Immutable after construction; all methods are const and thread-safe. Only one virtual call,
/// ComputeSampleWeights(), is made per time instant; everything per joint is shared code.
class JointTrajectory {
 public:
  virtual ~JointTrajectory() = default;

  int dof() const { return dof_; }
  /// Parameters of one joint (npj).
  int parameters_per_joint() const { return parameters_per_joint_; }
  /// dof * npj.
  int num_parameters() const { return dof_ * parameters_per_joint_; }
  /// Number of parameters of a joint that can be non-zero at one time (degree + 1 for B-splines,
  /// all of them for Fourier series).
  int support_width() const { return support_width_; }
  int num_anchors() const { return static_cast<int>(anchor_values_.cols()); }
  /// dof x num_anchors.
  const MatrixX& anchor_values() const { return anchor_values_; }
  /// Time span [s].
  double t_start() const { return t_start_; }
  double t_end() const { return t_end_; }

  /// Weights at time t [s] in [t_start, t_end]. Times within 1e-10 of the span length outside it
  /// are clamped, and times within 1e-14 (relative) of an end are that end, so t_end computed in
  /// another way still meets the end conditions exactly. Resizes `w` only if it does not have the
  /// sizes of MakeSampleWeights(), so a reused SampleWeights makes this allocation-free. Throws
  /// motid::Error for NaN or t outside.
  virtual void ComputeSampleWeights(double t, SampleWeights* w) const = 0;
  /// A SampleWeights with the right sizes (width x 3, num_anchors x 3).
  SampleWeights MakeSampleWeights() const;

  /// q, qd, qdd (each dof, [rad or m], per s, per s^2) at time t [s]; null outputs are skipped.
  /// Allocates a SampleWeights; use the overload below or TrajectoryGrid in loops.
  /// @param params  num_parameters().
  void Evaluate(const Eigen::Ref<const VectorX>& params, double t, VectorX* q, VectorX* qd,
                VectorX* qdd) const;
  /// Same with weights from ComputeSampleWeights(); allocation-free when outputs have size dof.
  void Evaluate(const Eigen::Ref<const VectorX>& params, const SampleWeights& w, VectorX* q,
                VectorX* qd, VectorX* qdd) const;

  /// Chain rule at one sample (Eq. 2): grad += (dq/da)^T dc_dq + (dqd/da)^T dc_dqd +
  /// (dqdd/da)^T dc_dqdd, in O(dof * width). Each dc_* has size dof, or 0 for "all zero".
  /// @param grad  num_parameters(), added to.
  void AccumulateSampleGradient(const SampleWeights& w, const Eigen::Ref<const VectorX>& dc_dq,
                                const Eigen::Ref<const VectorX>& dc_dqd,
                                const Eigen::Ref<const VectorX>& dc_dqdd, VectorX* grad) const;

  /// Dense dx/da at time t: (3 dof) x num_parameters, rows [q; qd; qdd]. For tests and small
  /// problems (allocates).
  MatrixX Jacobian(double t) const;

 protected:
  JointTrajectory(int dof, int parameters_per_joint, int support_width, double t_start,
                  double t_end, MatrixX anchor_values);
  JointTrajectory(const JointTrajectory&) = default;
  JointTrajectory& operator=(const JointTrajectory&) = default;

  /// t checked against the span (throws motid::Error) and clamped into it.
  double CheckedTime(double t) const;
  /// Sizes w as MakeSampleWeights() and zeroes it.
  void ResetSampleWeights(SampleWeights* w) const;

 private:
  int dof_;
  int parameters_per_joint_;
  int support_width_;
  double t_start_;
  double t_end_;
  MatrixX anchor_values_;
};

}  // namespace motid
