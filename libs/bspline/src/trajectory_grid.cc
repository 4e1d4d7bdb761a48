#include "motid/bspline/trajectory_grid.h"

#include <cmath>
#include <string>

#include <Eigen/QR>

#include "motid/core/error.h"

namespace motid {

namespace {

void CheckVectorSize(const char* what, Eigen::Index size, Eigen::Index expected) {
  if (size != expected)
    throw Error(std::string("TrajectoryGrid: ") + what + " has size " + std::to_string(size) +
                ", expected " + std::to_string(expected));
}

// dc_* arguments are either N x dof or empty (all zero).
void CheckSensitivity(const char* what, const Eigen::Ref<const MatrixX>& m, int rows, int cols) {
  if (m.size() == 0) return;
  if (m.rows() != rows || m.cols() != cols)
    throw Error(std::string("TrajectoryGrid: ") + what + " is " + std::to_string(m.rows()) + " x " +
                std::to_string(m.cols()) + ", expected " + std::to_string(rows) + " x " +
                std::to_string(cols) + " (or empty)");
}

void ResizeIfNeeded(MatrixX* m, int rows, int cols) {
  if (m != nullptr && (m->rows() != rows || m->cols() != cols)) m->resize(rows, cols);
}

void ResizeIfNeeded(VectorX* v, int n) {
  if (v != nullptr && v->size() != n) v->resize(n);
}

}  // namespace

VectorX UniformTimes(double t_start, double t_end, int num_samples) {
  if (num_samples < 2)
    throw Error("UniformTimes: num_samples must be >= 2, got " + std::to_string(num_samples));
  if (!std::isfinite(t_start) || !std::isfinite(t_end) || !(t_end > t_start))
    throw Error("UniformTimes: need finite t_start < t_end, got [" + std::to_string(t_start) +
                ", " + std::to_string(t_end) + "] s");
  VectorX times(num_samples);
  const double dt = (t_end - t_start) / (num_samples - 1);
  for (int k = 0; k < num_samples; ++k) times[k] = t_start + k * dt;
  times[num_samples - 1] = t_end;
  return times;
}

TrajectoryGrid::TrajectoryGrid(const JointTrajectory& trajectory, int num_samples)
    : TrajectoryGrid(trajectory,
                     UniformTimes(trajectory.t_start(), trajectory.t_end(), num_samples)) {}

TrajectoryGrid::TrajectoryGrid(const JointTrajectory& trajectory,
                               const Eigen::Ref<const VectorX>& times)
    : dof_(trajectory.dof()),
      parameters_per_joint_(trajectory.parameters_per_joint()),
      width_(trajectory.support_width()),
      times_(times) {
  const int n = num_samples();
  if (n == 0) throw Error("TrajectoryGrid: no sample times");
  first_.resize(n);
  weights_.resize(width_, 3 * n);
  const int na = trajectory.num_anchors();
  const MatrixX& anchor_values = trajectory.anchor_values();
  if (na > 0) offsets_.resize(3, static_cast<Eigen::Index>(n) * dof_);
  SampleWeights w = trajectory.MakeSampleWeights();
  for (int k = 0; k < n; ++k) {
    trajectory.ComputeSampleWeights(times_[k], &w);
    first_[k] = w.first;
    weights_.middleCols(3 * k, 3) = w.weights;
    if (na == 0) continue;
    for (int j = 0; j < dof_; ++j)
      offsets_.col(k * dof_ + j) = w.anchors.transpose() * anchor_values.row(j).transpose();
  }
}

void TrajectoryGrid::Evaluate(const Eigen::Ref<const VectorX>& params, MatrixX* q, MatrixX* qd,
                              MatrixX* qdd) const {
  CheckVectorSize("params", params.size(), num_parameters());
  const int n = num_samples();
  ResizeIfNeeded(q, n, dof_);
  ResizeIfNeeded(qd, n, dof_);
  ResizeIfNeeded(qdd, n, dof_);
  const bool has_offsets = offsets_.size() != 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Block<const MatrixX> W = weights(k);
    const int f = first_[k];
    for (int j = 0; j < dof_; ++j) {
      const Eigen::Ref<const VectorX>::ConstSegmentReturnType a =
          params.segment(j * parameters_per_joint_ + f, width_);
      double x0 = W.col(0).dot(a), x1 = W.col(1).dot(a), x2 = W.col(2).dot(a);
      if (has_offsets) {
        x0 += offsets_(0, k * dof_ + j);
        x1 += offsets_(1, k * dof_ + j);
        x2 += offsets_(2, k * dof_ + j);
      }
      if (q != nullptr) (*q)(k, j) = x0;
      if (qd != nullptr) (*qd)(k, j) = x1;
      if (qdd != nullptr) (*qdd)(k, j) = x2;
    }
  }
}

void TrajectoryGrid::EvaluateSample(const Eigen::Ref<const VectorX>& params, int k, VectorX* q,
                                    VectorX* qd, VectorX* qdd) const {
  CheckVectorSize("params", params.size(), num_parameters());
  if (k < 0 || k >= num_samples())
    throw Error("TrajectoryGrid: sample " + std::to_string(k) + " out of range [0, " +
                std::to_string(num_samples()) + ")");
  ResizeIfNeeded(q, dof_);
  ResizeIfNeeded(qd, dof_);
  ResizeIfNeeded(qdd, dof_);
  const Eigen::Block<const MatrixX> W = weights(k);
  const bool has_offsets = offsets_.size() != 0;
  for (int j = 0; j < dof_; ++j) {
    const Eigen::Ref<const VectorX>::ConstSegmentReturnType a =
        params.segment(j * parameters_per_joint_ + first_[k], width_);
    const double o0 = has_offsets ? offsets_(0, k * dof_ + j) : 0.0;
    const double o1 = has_offsets ? offsets_(1, k * dof_ + j) : 0.0;
    const double o2 = has_offsets ? offsets_(2, k * dof_ + j) : 0.0;
    if (q != nullptr) (*q)[j] = W.col(0).dot(a) + o0;
    if (qd != nullptr) (*qd)[j] = W.col(1).dot(a) + o1;
    if (qdd != nullptr) (*qdd)[j] = W.col(2).dot(a) + o2;
  }
}

void TrajectoryGrid::AccumulateGradient(const Eigen::Ref<const MatrixX>& dc_dq,
                                        const Eigen::Ref<const MatrixX>& dc_dqd,
                                        const Eigen::Ref<const MatrixX>& dc_dqdd,
                                        VectorX* grad) const {
  const int n = num_samples();
  CheckSensitivity("dc_dq", dc_dq, n, dof_);
  CheckSensitivity("dc_dqd", dc_dqd, n, dof_);
  CheckSensitivity("dc_dqdd", dc_dqdd, n, dof_);
  CheckVectorSize("grad", grad->size(), num_parameters());
  const bool use_q = dc_dq.size() != 0, use_qd = dc_dqd.size() != 0, use_qdd = dc_dqdd.size() != 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Block<const MatrixX> W = weights(k);
    for (int j = 0; j < dof_; ++j) {
      const double g0 = use_q ? dc_dq(k, j) : 0.0;
      const double g1 = use_qd ? dc_dqd(k, j) : 0.0;
      const double g2 = use_qdd ? dc_dqdd(k, j) : 0.0;
      grad->segment(j * parameters_per_joint_ + first_[k], width_) +=
          g0 * W.col(0) + g1 * W.col(1) + g2 * W.col(2);
    }
  }
}

void TrajectoryGrid::AccumulateSampleGradient(int k, const Eigen::Ref<const VectorX>& dc_dq,
                                              const Eigen::Ref<const VectorX>& dc_dqd,
                                              const Eigen::Ref<const VectorX>& dc_dqdd,
                                              VectorX* grad) const {
  if (k < 0 || k >= num_samples())
    throw Error("TrajectoryGrid: sample " + std::to_string(k) + " out of range [0, " +
                std::to_string(num_samples()) + ")");
  if (dc_dq.size() != 0) CheckVectorSize("dc_dq", dc_dq.size(), dof_);
  if (dc_dqd.size() != 0) CheckVectorSize("dc_dqd", dc_dqd.size(), dof_);
  if (dc_dqdd.size() != 0) CheckVectorSize("dc_dqdd", dc_dqdd.size(), dof_);
  CheckVectorSize("grad", grad->size(), num_parameters());
  const Eigen::Block<const MatrixX> W = weights(k);
  for (int j = 0; j < dof_; ++j) {
    const double g0 = dc_dq.size() != 0 ? dc_dq[j] : 0.0;
    const double g1 = dc_dqd.size() != 0 ? dc_dqd[j] : 0.0;
    const double g2 = dc_dqdd.size() != 0 ? dc_dqdd[j] : 0.0;
    grad->segment(j * parameters_per_joint_ + first_[k], width_) +=
        g0 * W.col(0) + g1 * W.col(1) + g2 * W.col(2);
  }
}

VectorX TrajectoryGrid::FitPositions(const Eigen::Ref<const MatrixX>& q_samples) const {
  const int n = num_samples();
  if (q_samples.rows() != n || q_samples.cols() != dof_)
    throw Error("TrajectoryGrid::FitPositions: q_samples is " + std::to_string(q_samples.rows()) +
                " x " + std::to_string(q_samples.cols()) + ", expected " + std::to_string(n) +
                " x " + std::to_string(dof_));
  if (!q_samples.allFinite()) throw Error("TrajectoryGrid::FitPositions: q_samples is not finite");
  // All joints share the design matrix A (N x npj); the anchors only shift the targets.
  MatrixX A = MatrixX::Zero(n, parameters_per_joint_);
  MatrixX b = q_samples;
  for (int k = 0; k < n; ++k) {
    A.row(k).segment(first_[k], width_) = weights_.col(3 * k).transpose();
    if (offsets_.size() != 0)
      for (int j = 0; j < dof_; ++j) b(k, j) -= offsets_(0, k * dof_ + j);
  }
  const Eigen::ColPivHouseholderQR<MatrixX> qr(A);
  if (qr.rank() < parameters_per_joint_)
    throw Error("TrajectoryGrid::FitPositions: the " + std::to_string(n) +
                " samples determine only " + std::to_string(qr.rank()) + " of the " +
                std::to_string(parameters_per_joint_) +
                " parameters per joint; sample the whole span more densely");
  const MatrixX x = qr.solve(b);  // npj x dof
  VectorX params(num_parameters());
  for (int j = 0; j < dof_; ++j)
    params.segment(j * parameters_per_joint_, parameters_per_joint_) = x.col(j);
  return params;
}

}  // namespace motid
