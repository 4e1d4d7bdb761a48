// A JointTrajectory's weights precomputed on a fixed time grid, for allocation-free evaluation
// of q, qd, qdd at every sample and for the chain rule of grid costs (paper Eq. 2).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "motid/bspline/joint_trajectory.h"
#include "motid/spatial/types.h"

namespace motid {

/// num_samples times from t_start to t_end inclusive, evenly spaced (the last one is t_end
/// exactly). Throws motid::Error if num_samples < 2 or the bounds are not finite and ordered.
VectorX UniformTimes(double t_start, double t_end, int num_samples);

/// Weights of a trajectory at N fixed times. It copies what it needs (no reference to the
/// trajectory is kept). Memory O(N * (3 width + 3 dof)); evaluation and gradients cost
/// O(N * dof * width) and do not allocate when the outputs already have their sizes.
/// Sample-indexed matrices are N x dof (column j: joint j's time series).
class TrajectoryGrid {
 public:
  /// Throws motid::Error if a time is NaN or outside the trajectory's span.
  TrajectoryGrid(const JointTrajectory& trajectory, const Eigen::Ref<const VectorX>& times);
  /// num_samples evenly spaced times covering the trajectory's span (UniformTimes()).
  TrajectoryGrid(const JointTrajectory& trajectory, int num_samples);

  int num_samples() const { return static_cast<int>(times_.size()); }
  int dof() const { return dof_; }
  int parameters_per_joint() const { return parameters_per_joint_; }
  int num_parameters() const { return dof_ * parameters_per_joint_; }
  int support_width() const { return width_; }
  /// N [s].
  const VectorX& times() const { return times_; }

  /// Sparse dx_k/da of sample k, as in SampleWeights: d(q_j, qd_j, qdd_j)(t_k) /
  /// d params[j * npj + first(k) + m] = weights(k).row(m), the same for every joint j.
  int first(int k) const { return first_[k]; }
  /// width x 3, columns q, qd, qdd.
  Eigen::Block<const MatrixX> weights(int k) const { return weights_.block(0, 3 * k, width_, 3); }

  /// q, qd, qdd at all samples, each N x dof; null outputs are skipped, others resized if needed.
  /// @param params  num_parameters().
  void Evaluate(const Eigen::Ref<const VectorX>& params, MatrixX* q, MatrixX* qd,
                MatrixX* qdd) const;
  /// q, qd, qdd (each dof) at sample k; null outputs are skipped.
  void EvaluateSample(const Eigen::Ref<const VectorX>& params, int k, VectorX* q, VectorX* qd,
                      VectorX* qdd) const;

  /// Chain rule over the grid (Eq. 2): grad += sum_k (dq_k/da)^T dc_dq.row(k)^T + (dqd_k/da)^T
  /// dc_dqd.row(k)^T + (dqdd_k/da)^T dc_dqdd.row(k)^T. Each dc_* is N x dof, or 0 x 0 for "all
  /// zero". @param grad  num_parameters(), added to.
  void AccumulateGradient(const Eigen::Ref<const MatrixX>& dc_dq,
                          const Eigen::Ref<const MatrixX>& dc_dqd,
                          const Eigen::Ref<const MatrixX>& dc_dqdd, VectorX* grad) const;
  /// The same for sample k alone; each dc_* has size dof, or 0 for "all zero".
  void AccumulateSampleGradient(int k, const Eigen::Ref<const VectorX>& dc_dq,
                                const Eigen::Ref<const VectorX>& dc_dqd,
                                const Eigen::Ref<const VectorX>& dc_dqdd, VectorX* grad) const;

  /// Least-squares parameters whose positions best match q_samples (N x dof) at the grid times,
  /// e.g. to start an optimization from an interpolated or recorded motion. Throws motid::Error if
  /// the samples do not determine every parameter (too few samples, or a basis not sampled).
  VectorX FitPositions(const Eigen::Ref<const MatrixX>& q_samples) const;

 private:
  int dof_;
  int parameters_per_joint_;
  int width_;
  VectorX times_;
  std::vector<int> first_;
  MatrixX weights_;  // width x 3N: columns 3k, 3k+1, 3k+2 for q, qd, qdd of sample k
  MatrixX offsets_;  // 3 dof x N: [q; qd; qdd] of sample k at zero parameters (empty: no anchors)
};

}  // namespace motid
