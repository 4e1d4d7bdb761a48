#include "motid/motion/problem.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/jacobians.h"
#include "motid/core/error.h"
#include "motid/spatial/skew.h"
#include "motid/spatial/so3.h"
#include "problem_internal.h"

namespace motid {

int QuantitySize(Quantity q) {
  switch (q) {
    case Quantity::kJointPosition:
    case Quantity::kJointVelocity:
    case Quantity::kJointAcceleration:
    case Quantity::kJointTorque:
    case Quantity::kPointDistance:
      return 1;
    case Quantity::kJointForce:
      return 6;
    default:
      return 3;
  }
}

namespace {

using internal::NeedsTrueAcceleration;

constexpr int kChunks = 64;  // fixed partition: results independent of the thread count

}  // namespace

MotionProblem::MotionProblem(const Model& model, std::shared_ptr<const JointTrajectory> trajectory,
                             const VectorX& times, std::vector<Term> terms,
                             MotionProblemOptions options)
    : model_(model),
      trajectory_(std::move(trajectory)),
      times_(times),
      terms_(std::move(terms)),
      options_(std::move(options)) {
  if (!trajectory_) throw Error("motion problem: no trajectory");
  if (trajectory_->dof() != model_.nv())
    throw Error("motion problem: trajectory has " + std::to_string(trajectory_->dof()) +
                " joints, model '" + model_.name() + "' has " + std::to_string(model_.nv()));
  const int K = static_cast<int>(times_.size());
  if (K < 2) throw Error("motion problem: need at least 2 samples");
  for (int k = 0; k < K; ++k) {
    if (!std::isfinite(times_[k]) || (k > 0 && times_[k] <= times_[k - 1]))
      throw Error("motion problem: sample times must be finite and increasing (sample " +
                  std::to_string(k) + ")");
  }
  for (int a : options_.free_anchors)
    if (a < 0 || a >= trajectory_->num_anchors())
      throw Error("motion problem: free anchor " + std::to_string(a) + " does not exist");
  // Trapezoidal quadrature weights.
  dt_ = VectorX::Zero(K);
  for (int k = 0; k + 1 < K; ++k) {
    const double h = times_[k + 1] - times_[k];
    dt_[k] += 0.5 * h;
    dt_[k + 1] += 0.5 * h;
  }
  weights_.resize(K);
  for (int k = 0; k < K; ++k) {
    weights_[k] = trajectory_->MakeSampleWeights();
    trajectory_->ComputeSampleWeights(times_[k], &weights_[k]);
  }
  sample_terms_.assign(K, {});
  for (int t = 0; t < static_cast<int>(terms_.size()); ++t) {
    Term& term = terms_[t];
    const std::string where = "term '" + term.name + "'";
    const int m = QuantitySize(term.quantity);
    const bool joint =
        term.quantity == Quantity::kJointPosition || term.quantity == Quantity::kJointVelocity ||
        term.quantity == Quantity::kJointAcceleration || term.quantity == Quantity::kJointTorque;
    if (joint && (term.coordinate < 0 || term.coordinate >= model_.nv()))
      throw Error(where + ": coordinate " + std::to_string(term.coordinate) + " does not exist");
    if (!joint && (term.point.link < 0 || term.point.link >= model_.num_links()))
      throw Error(where + ": link index " + std::to_string(term.point.link) + " does not exist");
    if (term.quantity == Quantity::kPointDistance &&
        (term.other.link < 0 || term.other.link >= model_.num_links()))
      throw Error(where + ": second link index does not exist");
    if (term.kind == TermKind::kTarget) {
      if (term.target.size() == 0) term.target = VectorX::Zero(m);
      if (term.target.size() != m)
        throw Error(where + ": target has " + std::to_string(term.target.size()) +
                    " components, expected " + std::to_string(m));
    } else {
      const double inf = std::numeric_limits<double>::infinity();
      if (term.lower.size() == 0) term.lower = VectorX::Constant(m, -inf);
      if (term.upper.size() == 0) term.upper = VectorX::Constant(m, inf);
      if (term.lower.size() != m || term.upper.size() != m)
        throw Error(where + ": bounds need " + std::to_string(m) + " components");
      if ((term.lower.array() > term.upper.array()).any())
        throw Error(where + ": lower bound above upper bound");
    }
    if (!(term.weight >= 0.0) || !std::isfinite(term.weight))
      throw Error(where + ": weight must be finite and non-negative");
    if (term.time >= 0.0) {
      int best = 0;
      for (int k = 1; k < K; ++k)
        if (std::abs(times_[k] - term.time) < std::abs(times_[best] - term.time)) best = k;
      const double tol = 1e-9 + 0.5 * (K > 1 ? (times_[K - 1] - times_[0]) / (K - 1) : 0.0);
      if (std::abs(times_[best] - term.time) > tol)
        throw Error(where + ": time " + std::to_string(term.time) + " s is outside the grid");
      sample_terms_[best].push_back(t);
    } else {
      for (int k = 0; k < K; ++k) sample_terms_[k].push_back(t);
    }
    if (NeedsTrueAcceleration(term.quantity))
      needs_kinematics_ = true;
    else
      needs_dynamics_ = true;
  }
}

MotionProblem::~MotionProblem() = default;

int MotionProblem::num_variables() const {
  return trajectory_->num_parameters() +
         static_cast<int>(options_.free_anchors.size()) * trajectory_->dof();
}

VectorX MotionProblem::InitialVariables(const VectorX& params) const {
  if (params.size() != trajectory_->num_parameters())
    throw Error("motion problem: " + std::to_string(params.size()) + " parameters given, " +
                std::to_string(trajectory_->num_parameters()) + " expected");
  VectorX z(num_variables());
  z.head(params.size()) = params;
  int offset = static_cast<int>(params.size());
  for (int a : options_.free_anchors) {
    z.segment(offset, trajectory_->dof()) = trajectory_->anchor_values().col(a);
    offset += trajectory_->dof();
  }
  return z;
}

void MotionProblem::Decode(const VectorX& z, VectorX* params, MatrixX* anchors) const {
  const int np = trajectory_->num_parameters();
  *params = z.head(np);
  *anchors = trajectory_->anchor_values();
  int offset = np;
  for (int a : options_.free_anchors) {
    anchors->col(a) = z.segment(offset, trajectory_->dof());
    offset += trajectory_->dof();
  }
}

MatrixX MotionProblem::AnchorValues(const VectorX& z) const {
  MatrixX anchors = trajectory_->anchor_values();
  int offset = trajectory_->num_parameters();
  for (int a : options_.free_anchors) {
    anchors.col(a) = z.segment(offset, model_.nv());
    offset += model_.nv();
  }
  return anchors;
}

void MotionProblem::SampleCoordinates(const VectorX& z, const MatrixX& anchors, int k,
                                      internal::MotionWorkspace* w) const {
  const SampleWeights& sw = weights_[k];
  const int width = static_cast<int>(sw.weights.rows());
  const int npj = trajectory_->parameters_per_joint();
  for (int j = 0; j < model_.nv(); ++j) {
    const auto a = z.segment(j * npj + sw.first, width);
    w->q[j] = sw.weights.col(0).dot(a);
    w->qd[j] = sw.weights.col(1).dot(a);
    w->qdd[j] = sw.weights.col(2).dot(a);
    if (anchors.cols() > 0) {
      w->q[j] += sw.anchors.col(0).dot(anchors.row(j).transpose());
      w->qd[j] += sw.anchors.col(1).dot(anchors.row(j).transpose());
      w->qdd[j] += sw.anchors.col(2).dot(anchors.row(j).transpose());
    }
  }
}

double MotionProblem::EvaluateChunk(const VectorX& z, int begin, int end, VectorX* gradient,
                                    internal::MotionWorkspace* w,
                                    std::vector<TermReport>* report) const {
  const int nv = model_.nv(), n = model_.num_links();
  const int npj = trajectory_->parameters_per_joint();
  const int np = trajectory_->num_parameters();
  const bool grad = gradient != nullptr;
  // Anchor values (dof x num_anchors) with the free ones taken from z.
  const MatrixX anchors = AnchorValues(z);
  double total = 0.0;
  for (int k = begin; k < end; ++k) {
    const std::vector<int>& active = sample_terms_[k];
    if (active.empty()) continue;
    const SampleWeights& sw = weights_[k];
    const int width = static_cast<int>(sw.weights.rows());
    SampleCoordinates(z, anchors, k, w);
    if (needs_dynamics_)
      ComputeJacobianTerms(model_, w->q, w->qd, w->qdd, JacobianTermsKind::kDynamics, &w->dyn);
    if (needs_kinematics_)
      ComputeJacobianTerms(model_, w->q, w->qd, w->qdd, JacobianTermsKind::kKinematics, &w->kin);
    if (grad) {
      w->g_x.setZero();
      w->g_tau.setZero();
      for (int i = 0; i < n; ++i) w->w_dyn[i].setZero(), w->w_kin[i].setZero();
    }
    bool any_tau = false;
    for (const int t : active) {
      const Term& term = terms_[t];
      const bool all_samples = term.time < 0.0;
      const double factor = all_samples ? dt_[k] : 1.0;
      const Data& d = NeedsTrueAcceleration(term.quantity) ? w->kin : w->dyn;
      const int m = QuantitySize(term.quantity);
      Vector3 e_orient = Vector3::Zero();
      const Eigen::Matrix<double, 6, 1> y = internal::TermQuantity(term, d, *w, &e_orient);
      // The term's value and dc/dy.
      Eigen::Matrix<double, 6, 1> gy = Eigen::Matrix<double, 6, 1>::Zero();
      double value = 0.0, violation = 0.0;
      if (term.kind == TermKind::kTarget) {
        // residual y - target (the orientation quantity is already the error to its target)
        Eigen::Matrix<double, 6, 1> r = y;
        if (term.quantity != Quantity::kLinkOrientation) r.head(m) -= term.target;
        // components beyond m are zero in y and r
        value = term.weight * factor * r.squaredNorm();
        gy = 2.0 * term.weight * factor * r;
        violation = r.cwiseAbs().maxCoeff();
      } else {
        const double rho = options_.penalty_weight * term.weight * factor;
        violation = -std::numeric_limits<double>::infinity();  // negative: the margin
        for (int i = 0; i < m; ++i) {
          const double hi = y[i] - (term.upper[i] - options_.penalty_margin);
          const double lo = (term.lower[i] + options_.penalty_margin) - y[i];
          if (hi > 0.0) value += rho * hi * hi, gy[i] += 2.0 * rho * hi;
          if (lo > 0.0) value += rho * lo * lo, gy[i] -= 2.0 * rho * lo;
          violation = std::max({violation, y[i] - term.upper[i], term.lower[i] - y[i]});
        }
      }
      total += value;
      if (report) {
        TermReport& r = (*report)[t];
        r.cost += value;
        // A non-finite quantity is an unknown violation, not none: std::max would drop it.
        for (int i = 0; i < m; ++i)
          if (!std::isfinite(y[i])) violation = std::numeric_limits<double>::quiet_NaN();
        if (std::isnan(violation) || violation > r.max_violation) {
          r.max_violation = violation;
          r.worst_time = times_[k];
        }
        for (int i = 0; i < m; ++i) {
          r.min_value = std::min(r.min_value, y[i]);
          r.max_value = std::max(r.max_value, y[i]);
        }
      }
      if (!grad || gy.isZero(0.0)) continue;
      any_tau |= internal::ChainTermGradient(model_, term, d, gy, e_orient, w);
    }
    if (!grad) continue;
    if (any_tau) {
      GetTorqueJacobianTransposeProduct(model_, &w->dyn, w->g_tau, JacobianVariables::kCoordinates,
                                        w->row);
      w->g_x += w->row;
    }
    for (int i = 0; i < n; ++i) {
      if (!w->w_dyn[i].isZero(0.0)) {
        GetLinkMotionJacobian(model_, w->dyn, i, JacobianVariables::kCoordinates, w->J);
        w->g_x.noalias() += w->J.transpose() * w->w_dyn[i];
      }
      if (!w->w_kin[i].isZero(0.0)) {
        GetLinkMotionJacobian(model_, w->kin, i, JacobianVariables::kCoordinates, w->J);
        w->g_x.noalias() += w->J.transpose() * w->w_kin[i];
      }
    }
    // Eq. 2: dc/da = dc/dx dx/da, with the sparse B-spline (or Fourier) weights.
    for (int j = 0; j < nv; ++j) {
      const Eigen::Vector3d gj(w->g_x[j], w->g_x[nv + j], w->g_x[2 * nv + j]);
      gradient->segment(j * npj + sw.first, width).noalias() += sw.weights * gj;
      int offset = np;
      for (int a : options_.free_anchors) {
        (*gradient)[offset + j] += sw.anchors.row(a).dot(gj.transpose());
        offset += nv;
      }
    }
  }
  return total;
}

double MotionProblem::Evaluate(const VectorX& z, VectorX* gradient) const {
  assert(z.size() == num_variables());
  const int K = static_cast<int>(times_.size());
  const int chunks = std::min(kChunks, K);
  std::vector<double> values(chunks, 0.0);
  std::vector<VectorX> grads(gradient ? chunks : 0);
  auto body = [&](int c) {
    // One workspace per thread, made again for another Model: compared by Model::id(), not by
    // address, since a Model rebuilt at the same address is another Model.
    thread_local std::unique_ptr<internal::MotionWorkspace> ws;
    thread_local std::uint64_t ws_model_id = 0;
    if (!ws || ws_model_id != model_.id()) {
      ws = std::make_unique<internal::MotionWorkspace>(model_);
      ws_model_id = model_.id();
    }
    const int begin = static_cast<int>(static_cast<long>(K) * c / chunks);
    const int end = static_cast<int>(static_cast<long>(K) * (c + 1) / chunks);
    VectorX* g = nullptr;
    if (gradient) {
      grads[c] = VectorX::Zero(num_variables());
      g = &grads[c];
    }
    values[c] = EvaluateChunk(z, begin, end, g, ws.get(), nullptr);
  };
  internal::RunChunks(options_.num_threads, chunks, body);
  double total = 0.0;
  for (int c = 0; c < chunks; ++c) total += values[c];  // fixed order: deterministic
  if (gradient) {
    gradient->setZero(num_variables());
    for (int c = 0; c < chunks; ++c) *gradient += grads[c];
  }
  return total;
}

std::vector<TermReport> MotionProblem::Report(const VectorX& z) const {
  std::vector<TermReport> report(terms_.size());
  for (size_t t = 0; t < terms_.size(); ++t) {
    report[t].name = terms_[t].name;
    report[t].max_violation = -std::numeric_limits<double>::infinity();
    report[t].min_value = std::numeric_limits<double>::infinity();
    report[t].max_value = -std::numeric_limits<double>::infinity();
  }
  internal::MotionWorkspace w(model_);
  EvaluateChunk(z, 0, static_cast<int>(times_.size()), nullptr, &w, &report);
  return report;
}

void MotionProblem::Sample(const VectorX& z, MatrixX* q, MatrixX* qd, MatrixX* qdd,
                           MatrixX* tau) const {
  const int K = static_cast<int>(times_.size()), nv = model_.nv();
  VectorX params;
  MatrixX anchors;
  Decode(z, &params, &anchors);
  const int npj = trajectory_->parameters_per_joint();
  q->resize(K, nv);
  qd->resize(K, nv);
  qdd->resize(K, nv);
  tau->resize(K, nv);
  Data d(model_);
  for (int k = 0; k < K; ++k) {
    const SampleWeights& sw = weights_[k];
    const int width = static_cast<int>(sw.weights.rows());
    for (int j = 0; j < nv; ++j) {
      const auto a = params.segment(j * npj + sw.first, width);
      Eigen::Vector3d x = sw.weights.transpose() * a;
      if (anchors.cols() > 0) x += sw.anchors.transpose() * anchors.row(j).transpose();
      (*q)(k, j) = x[0];
      (*qd)(k, j) = x[1];
      (*qdd)(k, j) = x[2];
    }
    const VectorX qk = q->row(k).transpose(), qdk = qd->row(k).transpose(),
                  qddk = qdd->row(k).transpose();
    tau->row(k) = ComputeInverseDynamics(model_, qk, qdk, qddk, &d).transpose();
  }
}

}  // namespace motid
