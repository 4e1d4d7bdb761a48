#include "motid/bspline/joint_trajectory.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "motid/core/error.h"

namespace motid {

namespace {

void CheckSize(const char* what, Eigen::Index size, Eigen::Index expected) {
  if (size != expected)
    throw Error(std::string("JointTrajectory: ") + what + " has size " + std::to_string(size) +
                ", expected " + std::to_string(expected));
}

void CheckWeights(const SampleWeights& w, int width, int num_anchors, int parameters_per_joint) {
  CheckSize("SampleWeights::weights rows", w.weights.rows(), width);
  CheckSize("SampleWeights::anchors rows", w.anchors.rows(), num_anchors);
  if (w.first < 0 || w.first + width > parameters_per_joint)
    throw Error("JointTrajectory: SampleWeights::first = " + std::to_string(w.first) +
                " is out of range for this trajectory");
}

void ResizeIfNeeded(VectorX* v, int n) {
  if (v != nullptr && v->size() != n) v->resize(n);
}

}  // namespace

JointTrajectory::JointTrajectory(int dof, int parameters_per_joint, int support_width,
                                 double t_start, double t_end, MatrixX anchor_values)
    : dof_(dof),
      parameters_per_joint_(parameters_per_joint),
      support_width_(support_width),
      t_start_(t_start),
      t_end_(t_end),
      anchor_values_(std::move(anchor_values)) {}

SampleWeights JointTrajectory::MakeSampleWeights() const {
  SampleWeights w;
  ResetSampleWeights(&w);
  return w;
}

void JointTrajectory::ResetSampleWeights(SampleWeights* w) const {
  if (w->weights.rows() != support_width_) w->weights.resize(support_width_, 3);
  if (w->anchors.rows() != num_anchors()) w->anchors.resize(num_anchors(), 3);
  w->weights.setZero();
  w->anchors.setZero();
  w->first = 0;
}

double JointTrajectory::CheckedTime(double t) const {
  const double span = t_end_ - t_start_;
  const double tol = 1e-10 * span;
  if (!(t >= t_start_ - tol && t <= t_end_ + tol))  // also rejects NaN
    throw Error("JointTrajectory: time " + std::to_string(t) + " s lies outside the span [" +
                std::to_string(t_start_) + ", " + std::to_string(t_end_) + "] s");
  // Times a few roundings from an end are that end, where boundary conditions hold exactly.
  const double snap = 1e-14 * std::max({std::abs(t_start_), std::abs(t_end_), span});
  if (t <= t_start_ + snap) return t_start_;
  if (t >= t_end_ - snap) return t_end_;
  return t;
}

void JointTrajectory::Evaluate(const Eigen::Ref<const VectorX>& params, double t, VectorX* q,
                               VectorX* qd, VectorX* qdd) const {
  SampleWeights w = MakeSampleWeights();
  ComputeSampleWeights(t, &w);
  Evaluate(params, w, q, qd, qdd);
}

void JointTrajectory::Evaluate(const Eigen::Ref<const VectorX>& params, const SampleWeights& w,
                               VectorX* q, VectorX* qd, VectorX* qdd) const {
  CheckSize("params", params.size(), num_parameters());
  CheckWeights(w, support_width_, num_anchors(), parameters_per_joint_);
  ResizeIfNeeded(q, dof_);
  ResizeIfNeeded(qd, dof_);
  ResizeIfNeeded(qdd, dof_);
  const int na = num_anchors();
  for (int j = 0; j < dof_; ++j) {
    const Eigen::Ref<const VectorX>::ConstSegmentReturnType a =
        params.segment(j * parameters_per_joint_ + w.first, support_width_);
    double x0 = w.weights.col(0).dot(a), x1 = w.weights.col(1).dot(a), x2 = w.weights.col(2).dot(a);
    for (int k = 0; k < na; ++k) {
      x0 += w.anchors(k, 0) * anchor_values_(j, k);
      x1 += w.anchors(k, 1) * anchor_values_(j, k);
      x2 += w.anchors(k, 2) * anchor_values_(j, k);
    }
    if (q != nullptr) (*q)[j] = x0;
    if (qd != nullptr) (*qd)[j] = x1;
    if (qdd != nullptr) (*qdd)[j] = x2;
  }
}

void JointTrajectory::AccumulateSampleGradient(const SampleWeights& w,
                                               const Eigen::Ref<const VectorX>& dc_dq,
                                               const Eigen::Ref<const VectorX>& dc_dqd,
                                               const Eigen::Ref<const VectorX>& dc_dqdd,
                                               VectorX* grad) const {
  if (dc_dq.size() != 0) CheckSize("dc_dq", dc_dq.size(), dof_);
  if (dc_dqd.size() != 0) CheckSize("dc_dqd", dc_dqd.size(), dof_);
  if (dc_dqdd.size() != 0) CheckSize("dc_dqdd", dc_dqdd.size(), dof_);
  CheckSize("grad", grad->size(), num_parameters());
  CheckWeights(w, support_width_, num_anchors(), parameters_per_joint_);
  for (int j = 0; j < dof_; ++j) {
    const double g0 = dc_dq.size() != 0 ? dc_dq[j] : 0.0;
    const double g1 = dc_dqd.size() != 0 ? dc_dqd[j] : 0.0;
    const double g2 = dc_dqdd.size() != 0 ? dc_dqdd[j] : 0.0;
    grad->segment(j * parameters_per_joint_ + w.first, support_width_) +=
        g0 * w.weights.col(0) + g1 * w.weights.col(1) + g2 * w.weights.col(2);
  }
}

MatrixX JointTrajectory::Jacobian(double t) const {
  SampleWeights w = MakeSampleWeights();
  ComputeSampleWeights(t, &w);
  MatrixX J = MatrixX::Zero(3 * dof_, num_parameters());
  for (int j = 0; j < dof_; ++j)
    for (int d = 0; d < 3; ++d)
      J.row(d * dof_ + j).segment(j * parameters_per_joint_ + w.first, support_width_) =
          w.weights.col(d).transpose();
  return J;
}

}  // namespace motid
