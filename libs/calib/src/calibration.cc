#include "motid/calib/calibration.h"

#include <cmath>
#include <memory>
#include <utility>

#include <ceres/ceres.h>

#include "motid/core/error.h"

namespace motid {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// x_m(q, g) - y_m of one marker in one frame; parameter blocks q (nv) and, when there are free
// geometric parameters, g.
class MarkerCost final : public ceres::CostFunction {
 public:
  MarkerCost(const Skeleton& skeleton, const SkeletonGeometry& base,
             const std::vector<GeometryParameter>& parameters, int marker, const Vector3& y,
             double scale)
      : skeleton_(skeleton),
        base_(base),
        parameters_(parameters),
        marker_(marker),
        y_(y),
        scale_(scale) {
    set_num_residuals(3);
    mutable_parameter_block_sizes()->push_back(skeleton.nv());
    if (!parameters.empty())
      mutable_parameter_block_sizes()->push_back(static_cast<int>(parameters.size()));
  }

  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    const int G = static_cast<int>(parameters_.size());
    SkeletonGeometry geometry =
        G > 0 ? Skeleton::ApplyParameters(parameters_, Eigen::Map<const VectorX>(x[1], G), base_)
              : base_;
    SkeletonWorkspace ws(skeleton_);
    ws.Compute(geometry, x[0]);
    const Vector3 e = scale_ * (ws.marker(marker_) - y_);
    if (!e.allFinite()) return false;
    residuals[0] = e[0];
    residuals[1] = e[1];
    residuals[2] = e[2];
    if (jacobians == nullptr) return true;
    if (jacobians[0] != nullptr) {
      Matrix3X J(3, skeleton_.nv());
      ws.MarkerJacobianQ(marker_, J);
      Eigen::Map<RowMatrix>(jacobians[0], 3, skeleton_.nv()) = scale_ * J;
    }
    if (G > 0 && jacobians[1] != nullptr) {
      Matrix3X J(3, G);
      ws.MarkerJacobianGeometry(marker_, parameters_, J);
      Eigen::Map<RowMatrix>(jacobians[1], 3, G) = scale_ * J;
    }
    return true;
  }

 private:
  const Skeleton& skeleton_;
  const SkeletonGeometry& base_;
  const std::vector<GeometryParameter>& parameters_;
  int marker_;
  Vector3 y_;
  double scale_;
};

// sqrt(w) (q_c - value) of every coordinate task of one frame.
class TaskCost final : public ceres::CostFunction {
 public:
  TaskCost(int nv, const std::vector<CoordinateTask>& tasks) : nv_(nv), tasks_(tasks) {
    set_num_residuals(static_cast<int>(tasks.size()));
    mutable_parameter_block_sizes()->push_back(nv);
  }
  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    for (std::size_t k = 0; k < tasks_.size(); ++k)
      residuals[k] = std::sqrt(tasks_[k].weight) * (x[0][tasks_[k].coordinate] - tasks_[k].value);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<RowMatrix> J(jacobians[0], static_cast<int>(tasks_.size()), nv_);
      J.setZero();
      for (std::size_t k = 0; k < tasks_.size(); ++k)
        J(static_cast<int>(k), tasks_[k].coordinate) = std::sqrt(tasks_[k].weight);
    }
    return true;
  }

 private:
  int nv_;
  const std::vector<CoordinateTask>& tasks_;
};

// (g_k - nominal_k) / sigma_k for the parameters with a prior.
class PriorCost final : public ceres::CostFunction {
 public:
  PriorCost(const std::vector<GeometryParameter>& parameters, double noise)
      : parameters_(parameters), noise_(noise) {
    for (std::size_t k = 0; k < parameters.size(); ++k)
      if (std::isfinite(parameters[k].prior_sigma)) with_prior_.push_back(static_cast<int>(k));
    set_num_residuals(static_cast<int>(with_prior_.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(parameters.size()));
  }
  bool empty() const { return with_prior_.empty(); }
  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    const int G = static_cast<int>(parameters_.size());
    for (std::size_t r = 0; r < with_prior_.size(); ++r) {
      const GeometryParameter& p = parameters_[with_prior_[r]];
      residuals[r] = noise_ * (x[0][with_prior_[r]] - p.nominal()) / p.prior_sigma;
    }
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<RowMatrix> J(jacobians[0], static_cast<int>(with_prior_.size()), G);
      J.setZero();
      for (std::size_t r = 0; r < with_prior_.size(); ++r)
        J(static_cast<int>(r), with_prior_[r]) = noise_ / parameters_[with_prior_[r]].prior_sigma;
    }
    return true;
  }

 private:
  const std::vector<GeometryParameter>& parameters_;
  double noise_;
  std::vector<int> with_prior_;
};

bool Observed(const Eigen::Ref<const VectorX>& y, int m) {
  return std::isfinite(y[3 * m]) && std::isfinite(y[3 * m + 1]) && std::isfinite(y[3 * m + 2]);
}

// Reports every iteration to CalibrationOptions::progress.
class ProgressCallback final : public ceres::IterationCallback {
 public:
  explicit ProgressCallback(const CalibrationOptions& options) : options_(options) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    options_.progress(s.iteration, options_.max_iterations, s.cost);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const CalibrationOptions& options_;
};

}  // namespace

bool CalibrationOptions::IsValid(const Skeleton& skeleton, std::string* why) const {
  const auto fail = [&](std::string message) {
    if (why) *why = std::move(message);
    return false;
  };
  try {
    objective.Validate(skeleton);
  } catch (const Error& e) {
    return fail(e.what());
  }
  for (const GeometryParameter& p : parameters) {
    const int limit = p.kind == GeometryParameterKind::kMarkerOffset ? skeleton.num_markers()
                                                                     : skeleton.num_links();
    if (p.index < 0 || p.index >= limit) return fail(p.name + ": index out of range");
    if (p.axis < -1 || p.axis > 2 || (p.axis < 0 && p.kind != GeometryParameterKind::kScale))
      return fail(p.name + ": invalid axis");
    if (p.kind == GeometryParameterKind::kJointOffset && skeleton.model().parent(p.index) < 0)
      return fail(p.name + ": the root placement cannot be calibrated");
    if (!(p.lower <= p.nominal() && p.nominal() <= p.upper))
      return fail(p.name + ": bounds must contain the nominal value");
    if (!(p.prior_sigma > 0.0)) return fail(p.name + ": prior sigma must be > 0");
  }
  if (!(marker_noise > 0.0) || !std::isfinite(marker_noise))
    return fail("marker_noise: must be finite and > 0");
  if (max_iterations < 1) return fail("max_iterations: must be >= 1");
  if (threads < 1) return fail("threads: must be >= 1");
  return true;
}

void EvaluateFrameResidual(const Skeleton& skeleton, const SkeletonGeometry& base,
                           const CalibrationOptions& options,
                           const Eigen::Ref<const VectorX>& measured, const VectorX& q,
                           const VectorX& g, VectorX* residual, MatrixX* J_q, MatrixX* J_g) {
  const int nv = skeleton.nv();
  const int G = static_cast<int>(options.parameters.size());
  const IkObjective& obj = options.objective;
  std::vector<std::unique_ptr<ceres::CostFunction>> costs;
  for (int m = 0; m < skeleton.num_markers(); ++m)
    if (obj.marker_weights[m] > 0.0 && Observed(measured, m))
      costs.push_back(std::make_unique<MarkerCost>(skeleton, base, options.parameters, m,
                                                   measured.segment<3>(3 * m),
                                                   std::sqrt(obj.marker_weights[m])));
  const int rows = 3 * static_cast<int>(costs.size()) + static_cast<int>(obj.tasks.size());
  residual->resize(rows);
  J_q->setZero(rows, nv);
  J_g->setZero(rows, G);
  RowMatrix Jq(3, nv), Jg(3, std::max(G, 1));
  const double* x[2] = {q.data(), g.data()};
  double* jac[2] = {Jq.data(), Jg.data()};
  for (std::size_t k = 0; k < costs.size(); ++k) {
    costs[k]->Evaluate(x, residual->data() + 3 * k, jac);
    J_q->middleRows(3 * static_cast<int>(k), 3) = Jq;
    if (G > 0) J_g->middleRows(3 * static_cast<int>(k), 3) = Jg;
  }
  if (!obj.tasks.empty()) {
    TaskCost task(nv, obj.tasks);
    RowMatrix Jt(obj.tasks.size(), nv);
    double* jt[1] = {Jt.data()};
    task.Evaluate(x, residual->data() + 3 * costs.size(), jt);
    J_q->bottomRows(obj.tasks.size()) = Jt;
  }
}

CalibrationResult Calibrate(const Skeleton& skeleton, const SkeletonGeometry& base,
                            const MatrixX& measured, const MatrixX& q_start,
                            const CalibrationOptions& options) {
  std::string why;
  if (!options.IsValid(skeleton, &why)) throw Error("calibration: " + why);
  const int F = static_cast<int>(measured.rows());
  const int nv = skeleton.nv();
  const int G = static_cast<int>(options.parameters.size());
  if (measured.cols() != 3 * skeleton.num_markers())
    throw Error("calibration: marker columns do not match the marker set");
  if (options.frame_marker_weights.size() > 0 &&
      (options.frame_marker_weights.rows() != F ||
       options.frame_marker_weights.cols() != skeleton.num_markers() ||
       !options.frame_marker_weights.allFinite() ||
       !(options.frame_marker_weights.array() >= 0.0).all()))
    throw Error("calibration: frame_marker_weights must be frames x markers, finite and >= 0");
  if (q_start.rows() != F || q_start.cols() != nv)
    throw Error("calibration: q_start must be frames x nv");
  const IkObjective& obj = options.objective;

  CalibrationResult result;
  result.q = q_start;
  result.g = Skeleton::ExtractParameters(options.parameters, base);
  for (int k = 0; k < G; ++k)
    result.g[k] = std::clamp(result.g[k], options.parameters[k].lower, options.parameters[k].upper);

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  double* g = G > 0 ? result.g.data() : nullptr;
  // Row-major copies of the frames' coordinates, one parameter block each.
  RowMatrix q = q_start;
  for (int f = 0; f < F; ++f) {
    double* qf = q.row(f).data();
    const VectorX y = measured.row(f).transpose();
    int residual_blocks = 0;
    for (int m = 0; m < skeleton.num_markers(); ++m) {
      const double w = options.frame_marker_weights.size() > 0 ? options.frame_marker_weights(f, m)
                                                               : obj.marker_weights[m];
      if (!(w > 0.0) || !Observed(y, m)) continue;
      const bool robust = obj.robust_scale > 0.0;
      auto* cost = new MarkerCost(skeleton, base, options.parameters, m, y.segment<3>(3 * m),
                                  robust ? 1.0 : std::sqrt(w));
      ceres::LossFunction* loss =
          robust ? new ceres::ScaledLoss(new ceres::CauchyLoss(obj.robust_scale), w,
                                         ceres::TAKE_OWNERSHIP)
                 : nullptr;
      if (G > 0)
        problem.AddResidualBlock(cost, loss, qf, g);
      else
        problem.AddResidualBlock(cost, loss, qf);
      ++residual_blocks;
    }
    if (!obj.tasks.empty()) {
      problem.AddResidualBlock(new TaskCost(nv, obj.tasks), nullptr, qf);
      ++residual_blocks;
    }
    if (residual_blocks == 0) continue;
    for (int i = 0; i < nv; ++i) {
      if (std::isfinite(obj.lower[i])) problem.SetParameterLowerBound(qf, i, obj.lower[i]);
      if (std::isfinite(obj.upper[i])) problem.SetParameterUpperBound(qf, i, obj.upper[i]);
    }
    ordering->AddElementToGroup(qf, 0);
  }
  if (G > 0) {
    auto prior = std::make_unique<PriorCost>(options.parameters, options.marker_noise);
    if (!prior->empty()) problem.AddResidualBlock(prior.release(), nullptr, g);
    if (!problem.HasParameterBlock(g)) problem.AddParameterBlock(g, G);
    for (int k = 0; k < G; ++k) {
      if (std::isfinite(options.parameters[k].lower))
        problem.SetParameterLowerBound(g, k, options.parameters[k].lower);
      if (std::isfinite(options.parameters[k].upper))
        problem.SetParameterUpperBound(g, k, options.parameters[k].upper);
    }
    ordering->AddElementToGroup(g, 1);
  }

  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::TRUST_REGION;
  solver_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver_options.linear_solver_type = G > 0 ? ceres::DENSE_SCHUR : ceres::DENSE_QR;
  if (G > 0) solver_options.linear_solver_ordering = ordering;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.num_threads = options.threads;
  solver_options.logging_type = ceres::SILENT;
  ProgressCallback progress(options);
  if (options.progress) solver_options.callbacks.push_back(&progress);
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);

  result.q = q;
  result.geometry = Skeleton::ApplyParameters(options.parameters, result.g, base);
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  result.iterations = static_cast<int>(summary.iterations.size());
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  result.report = summary.BriefReport();
  if (!summary.IsSolutionUsable()) throw std::runtime_error("calibration failed: " + result.report);
  return result;
}

}  // namespace motid
