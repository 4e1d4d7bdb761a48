#include "motid/dynamics/residual_reduction.h"

#include <cmath>
#include <memory>
#include <utility>

#include <ceres/ceres.h>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/jacobians.h"
#include "motid/core/error.h"

namespace motid {
namespace {

constexpr double kDegree = M_PI / 180.0;

// A frame's root residual as a Ceres cost: one parameter block per active basis (nv control
// points, one per coordinate).
class RootResidualCost final : public ceres::CostFunction {
 public:
  explicit RootResidualCost(std::unique_ptr<FrameRootResidual> term)
      : term_(std::move(term)), data_(std::make_unique<Data>(*term_->model())) {
    set_num_residuals(6);
    nv_ = term_->model()->nv();
    for (int m = 0; m < term_->width(); ++m) mutable_parameter_block_sizes()->push_back(nv_);
    active_.resize(nv_, term_->width());
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    for (int m = 0; m < term_->width(); ++m)
      active_.col(m) = Eigen::Map<const VectorX>(parameters[m], nv_);
    Vector6 r;
    const bool want = jacobians != nullptr;
    term_->Evaluate(active_, &r, want ? &J_ : nullptr, data_.get());
    Eigen::Map<Vector6> out(residuals);
    out = r;
    if (want)
      for (int m = 0; m < term_->width(); ++m)
        if (jacobians[m])
          Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>>(
              jacobians[m], 6, nv_) = J_.middleCols(m * nv_, nv_);
    return r.allFinite() && (!want || J_.allFinite());
  }

 private:
  std::unique_ptr<FrameRootResidual> term_;
  std::unique_ptr<Data> data_;
  int nv_ = 0;
  mutable MatrixX active_, J_;
};

// A frame's tracking residual dq_j(t) / scale_j, linear in the active control points.
class TrackingCost final : public ceres::CostFunction {
 public:
  TrackingCost(SampleWeights w, VectorX inverse_scale)
      : w_(std::move(w)), inv_(std::move(inverse_scale)) {
    set_num_residuals(static_cast<int>(inv_.size()));
    for (int m = 0; m < w_.weights.rows(); ++m)
      mutable_parameter_block_sizes()->push_back(static_cast<int>(inv_.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int nv = static_cast<int>(inv_.size());
    Eigen::Map<VectorX> r(residuals, nv);
    r.setZero();
    for (int m = 0; m < w_.weights.rows(); ++m) {
      r += w_.weights(m, 0) * Eigen::Map<const VectorX>(parameters[m], nv);
      if (jacobians && jacobians[m]) {
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(
            jacobians[m], nv, nv);
        J.setZero();
        J.diagonal() = w_.weights(m, 0) * inv_;
      }
    }
    r.array() *= inv_.array();
    return true;
  }

 private:
  SampleWeights w_;
  VectorX inv_;
};

Eigen::Vector3d WorldResidual(const Data& d, bool force) {
  return d.pose[0].R * (force ? d.f_joint[0].head<3>() : d.f_joint[0].tail<3>());
}

}  // namespace

bool ResidualReductionOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  auto positive = [](double x) { return x > 0.0 && std::isfinite(x); };
  if (!positive(knot_spacing)) return fail("knot_spacing must be a positive number of seconds");
  if (degree < 3 || degree > 5) return fail("degree must be 3, 4 or 5");
  if (!positive(force_scale) || !positive(moment_scale) || !positive(angle_scale_deg) ||
      !positive(translation_scale))
    return fail("the residual and tracking scales must be positive");
  if (!positive(max_angle_change_deg) || !positive(max_translation_change))
    return fail("the change bounds must be positive");
  if (max_iterations < 1) return fail("max_iterations must be at least 1");
  return true;
}

BSplineTrajectory CorrectionSpline(const VectorX& time, int dof,
                                   const ResidualReductionOptions& options) {
  const double span = time[time.size() - 1] - time[0];
  const int spans = std::max(1, static_cast<int>(std::ceil(span / options.knot_spacing - 1e-9)));
  BSplineOptions o;
  o.dof = dof;
  o.degree = options.degree;
  o.num_bases = spans + options.degree;
  o.spacing = std::max(span, 1e-9) / spans;
  o.t_start = time[0];
  return BSplineTrajectory(o);
}

FrameRootResidual::FrameRootResidual(const Model& model, const Eigen::Ref<const VectorX>& q,
                                     const Eigen::Ref<const VectorX>& qd,
                                     const Eigen::Ref<const VectorX>& qdd,
                                     std::vector<ExternalWrench> loads, SampleWeights weights,
                                     const ResidualReductionOptions& options)
    : model_(&model),
      q_(q),
      qd_(qd),
      qdd_(qdd),
      loads_(std::move(loads)),
      weights_(std::move(weights)) {
  scale_ << Vector3::Constant(1.0 / options.force_scale),
      Vector3::Constant(1.0 / options.moment_scale);
  const int nv = model.nv();
  root_rows_.resize(6, 3 * nv);
  dtau_dq_.resize(nv, nv);
  x_q_.resize(nv);
  x_qd_.resize(nv);
  x_qdd_.resize(nv);
}

void FrameRootResidual::Evaluate(const Eigen::Ref<const MatrixX>& active, Vector6* r, MatrixX* J,
                                 Data* data) const {
  const Model& model = *model_;
  const int nv = model.nv(), width = this->width();
  assert(active.rows() == nv && active.cols() == width);
  x_q_ = q_;
  x_qd_ = qd_;
  x_qdd_ = qdd_;
  for (int m = 0; m < width; ++m) {
    x_q_ += weights_.weights(m, 0) * active.col(m);
    x_qd_ += weights_.weights(m, 1) * active.col(m);
    x_qdd_ += weights_.weights(m, 2) * active.col(m);
  }
  // Root rows of the generalized forces with the loads (a free root: the wrench in the root
  // frame; OpenSim's pelvis: its six coordinates' forces).
  *r = scale_.cwiseProduct(
      ComputeInverseDynamics(model, x_q_, x_qd_, x_qdd_, loads_, data).head<6>());
  if (J == nullptr) return;
  ComputeJacobianTerms(model, x_q_, x_qd_, x_qdd_, JacobianTermsKind::kDynamics, data);
  GetTorqueJacobianRows(model, *data, 0, JacobianVariables::kCoordinates, root_rows_);
  dtau_dq_.setZero();
  AddExternalWrenchTorqueJacobian(model, *data, loads_, JacobianVariables::kCoordinates, dtau_dq_);
  root_rows_.leftCols(nv) += dtau_dq_.topRows(6);
  J->resize(6, nv * width);
  for (int m = 0; m < width; ++m)
    J->middleCols(m * nv, nv) =
        scale_.asDiagonal() * (weights_.weights(m, 0) * root_rows_.leftCols(nv) +
                               weights_.weights(m, 1) * root_rows_.middleCols(nv, nv) +
                               weights_.weights(m, 2) * root_rows_.rightCols(nv));
}

void FrameRootResidual::NumericJacobian(const Eigen::Ref<const MatrixX>& active, double h,
                                        MatrixX* J, Data* data) const {
  const int nv = model_->nv(), width = this->width();
  J->resize(6, nv * width);
  MatrixX x = active;
  Vector6 rp, rm;
  for (int m = 0; m < width; ++m)
    for (int j = 0; j < nv; ++j) {
      const double keep = x(j, m);
      x(j, m) = keep + h;
      Evaluate(x, &rp, nullptr, data);
      x(j, m) = keep - h;
      Evaluate(x, &rm, nullptr, data);
      x(j, m) = keep;
      J->col(m * nv + j) = (rp - rm) / (2.0 * h);
    }
}

ResidualReductionResult ReduceResiduals(const Model& model, const ResidualReductionInput& input,
                                        const ResidualReductionOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw Error("reduce_residuals: " + why);
  const int nv = model.nv(), T = static_cast<int>(input.time.size());
  if (model.num_links() == 0 || model.link(0).nv != 6)
    throw Error("reduce_residuals: the model's root joint must have 6 coordinates");
  if (T < 2 || input.q.rows() != T || input.qd.rows() != T || input.qdd.rows() != T ||
      input.q.cols() != nv || input.qd.cols() != nv || input.qdd.cols() != nv ||
      static_cast<int>(input.loads.size()) != T || static_cast<int>(input.rotational.size()) != nv)
    throw Error("reduce_residuals: the trial's sizes do not match the model (" + std::to_string(T) +
                " frames, " + std::to_string(nv) + " coordinates)");
  if (!input.q.allFinite() || !input.qd.allFinite() || !input.qdd.allFinite() ||
      !input.time.allFinite())
    throw Error("reduce_residuals: the trial has non-finite coordinates or times");

  const BSplineTrajectory spline = CorrectionSpline(input.time, nv, options);
  const int n = spline.num_bases();
  // Control points: block i holds basis i of every coordinate.
  std::vector<VectorX> blocks(static_cast<std::size_t>(n), VectorX::Zero(nv));
  VectorX inv_scale(nv), bound(nv);
  for (int j = 0; j < nv; ++j) {
    const bool rot = input.rotational[static_cast<std::size_t>(j)];
    inv_scale[j] = 1.0 / (rot ? options.angle_scale_deg * kDegree : options.translation_scale);
    bound[j] = rot ? options.max_angle_change_deg * kDegree : options.max_translation_change;
  }

  ceres::Problem::Options po;
  ceres::Problem problem(po);
  for (VectorX& b : blocks) problem.AddParameterBlock(b.data(), nv);
  for (int f = 0; f < T; ++f) {
    SampleWeights w = spline.MakeSampleWeights();
    spline.ComputeSampleWeights(input.time[f], &w);
    std::vector<double*> active;
    for (int m = 0; m < w.weights.rows(); ++m)
      active.push_back(blocks[static_cast<std::size_t>(w.first + m)].data());
    problem.AddResidualBlock(
        new RootResidualCost(std::make_unique<FrameRootResidual>(
            model, input.q.row(f).transpose(), input.qd.row(f).transpose(),
            input.qdd.row(f).transpose(), input.loads[static_cast<std::size_t>(f)], w, options)),
        nullptr, active);
    problem.AddResidualBlock(new TrackingCost(w, inv_scale), nullptr, active);
  }
  for (VectorX& b : blocks)
    for (int j = 0; j < nv; ++j) {
      problem.SetParameterLowerBound(b.data(), j, -bound[j]);
      problem.SetParameterUpperBound(b.data(), j, bound[j]);
    }

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  so.max_num_iterations = options.max_iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);

  ResidualReductionResult out;
  out.iterations = static_cast<int>(summary.iterations.size());
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.message = summary.BriefReport();
  out.q = input.q;
  out.qd = input.qd;
  out.qdd = input.qdd;
  VectorX params(spline.num_parameters());
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < n; ++i)
      params[j * spline.parameters_per_joint() + i] = blocks[static_cast<std::size_t>(i)][j];
  out.force_before.resize(T, 3);
  out.moment_before.resize(T, 3);
  out.force_after.resize(T, 3);
  out.moment_after.resize(T, 3);
  out.change_rms = VectorX::Zero(nv);
  out.change_max = VectorX::Zero(nv);
  Data d(model);
  VectorX dq(nv), dqd(nv), dqdd(nv);
  SampleWeights w = spline.MakeSampleWeights();
  for (int f = 0; f < T; ++f) {
    const std::vector<ExternalWrench>& loads = input.loads[static_cast<std::size_t>(f)];
    ComputeInverseDynamics(model, input.q.row(f).transpose(), input.qd.row(f).transpose(),
                           input.qdd.row(f).transpose(), loads, &d);
    out.force_before.row(f) = WorldResidual(d, true).transpose();
    out.moment_before.row(f) = WorldResidual(d, false).transpose();
    spline.ComputeSampleWeights(input.time[f], &w);
    spline.Evaluate(params, w, &dq, &dqd, &dqdd);
    out.q.row(f) += dq.transpose();
    out.qd.row(f) += dqd.transpose();
    out.qdd.row(f) += dqdd.transpose();
    ComputeInverseDynamics(model, out.q.row(f).transpose(), out.qd.row(f).transpose(),
                           out.qdd.row(f).transpose(), loads, &d);
    out.force_after.row(f) = WorldResidual(d, true).transpose();
    out.moment_after.row(f) = WorldResidual(d, false).transpose();
    out.change_rms.array() += dq.array().square();
    out.change_max = out.change_max.cwiseMax(dq.cwiseAbs());
  }
  out.change_rms = (out.change_rms / T).cwiseSqrt();
  return out;
}

}  // namespace motid
