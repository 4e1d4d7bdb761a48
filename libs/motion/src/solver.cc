#include "motid/motion/solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/types.h>
#include <Eigen/Cholesky>

#include "motid/core/error.h"

namespace motid {

namespace {

class Objective final : public ceres::FirstOrderFunction {
 public:
  Objective(const MotionProblem& problem, const MotionSolverOptions& options)
      : problem_(problem), options_(options) {}
  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    const Eigen::Map<const VectorX> z(parameters, NumParameters());
    const VectorX zc = z;
    if (gradient && options_.finite_difference_gradient) {
      *cost = problem_.Evaluate(zc, nullptr);
      VectorX zp = zc;
      const double h = options_.finite_difference_step;
      for (int i = 0; i < NumParameters(); ++i) {
        zp[i] = zc[i] + h;
        const double up = problem_.Evaluate(zp, nullptr);
        zp[i] = zc[i] - h;
        const double down = problem_.Evaluate(zp, nullptr);
        zp[i] = zc[i];
        gradient[i] = (up - down) / (2.0 * h);
      }
      return std::isfinite(*cost) &&
             Eigen::Map<const VectorX>(gradient, NumParameters()).allFinite();
    }
    if (gradient) {
      VectorX g;
      *cost = problem_.Evaluate(zc, &g);
      Eigen::Map<VectorX>(gradient, NumParameters()) = g;
      return std::isfinite(*cost) && g.allFinite();  // never throw through Ceres
    }
    *cost = problem_.Evaluate(zc, nullptr);
    return std::isfinite(*cost);
  }
  int NumParameters() const override { return problem_.num_variables(); }

 private:
  const MotionProblem& problem_;
  const MotionSolverOptions& options_;
};

class Progress final : public ceres::IterationCallback {
 public:
  Progress(const MotionSolverOptions& o, int stage) : options_(o), stage_(stage) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (options_.progress && !options_.progress(stage_, s.iteration, s.cost))
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const MotionSolverOptions& options_;
  int stage_;
};

struct StageResult {
  int iterations = 0;
  double final_cost = 0.0;
  std::string message;
  bool capped = false;  // stopped by max_iterations
};

// One penalty stage by Levenberg-Marquardt: steps (H + lambda D) delta = -g on the Gauss-Newton
// model (g = 2 J^T r, H = 2 J^T J, D = diag H), accepted when the objective falls by at least a
// small fraction of the predicted decrease, with Nielsen's update of lambda.
StageResult LevenbergMarquardtStage(const MotionProblem& problem, const MotionSolverOptions& o,
                                    int stage, VectorX* z) {
  StageResult out;
  const Eigen::Index nz = z->size();
  VectorX g, delta, trial;
  MatrixX H, A(nz, nz);
  Eigen::LLT<MatrixX> llt(nz);
  double cost = problem.EvaluateNormalEquations(*z, &g, &H);
  out.final_cost = cost;
  if (!std::isfinite(cost) || !g.allFinite() || !H.allFinite()) {
    out.message = "the objective or its derivatives are not finite at the start";
    return out;
  }
  double lambda = o.lm_initial_damping, nu = 2.0;
  out.message = "maximum number of iterations reached";
  while (out.iterations < o.max_iterations) {
    if (g.lpNorm<Eigen::Infinity>() <= o.gradient_tolerance) {
      out.message = "gradient tolerance reached";
      break;
    }
    const double dmax = std::max(H.diagonal().maxCoeff(), 1e-300);
    A = H;
    A.diagonal() += lambda * H.diagonal().cwiseMax(1e-12 * dmax);
    llt.compute(A);
    ++out.iterations;
    bool accepted = false;
    double decrease = 0.0;
    if (llt.info() == Eigen::Success) {
      delta = llt.solve(-g);
      if (delta.norm() <= o.parameter_tolerance * (z->norm() + o.parameter_tolerance)) {
        out.message = "parameter tolerance reached";
        break;
      }
      trial = *z + delta;
      const double trial_cost = problem.Evaluate(trial, nullptr);
      const double predicted = -(g.dot(delta) + 0.5 * delta.dot(H * delta));
      decrease = cost - trial_cost;
      if (std::isfinite(trial_cost) && predicted > 0.0 && decrease > 1e-3 * predicted) {
        accepted = true;
        const double ratio = decrease / predicted;
        lambda *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * ratio - 1.0, 3));
        nu = 2.0;
        *z = trial;
        cost = problem.EvaluateNormalEquations(*z, &g, &H);
        out.final_cost = cost;
      }
    }
    if (o.progress && !o.progress(stage, out.iterations, cost)) {
      out.message = "stopped by the progress callback";
      break;
    }
    if (accepted) {
      if (decrease <= o.lm_function_tolerance * (cost + decrease)) {
        out.message = "function tolerance reached";
        break;
      }
    } else {
      lambda *= nu;
      nu *= 2.0;
      if (lambda > 1e20) {
        out.message = "no descent step found (damping limit)";
        break;
      }
    }
  }
  out.capped = out.message == "maximum number of iterations reached";
  return out;
}

bool Satisfied(const MotionProblem& problem, const std::vector<TermReport>& report,
               const MotionSolverOptions& o) {
  for (size_t t = 0; t < report.size(); ++t) {
    const Term& term = problem.terms()[t];
    // Written so that a NaN violation (a trajectory that is not finite) is not within tolerance.
    if (term.kind == TermKind::kBounds && !(report[t].max_violation <= o.violation_tolerance))
      return false;
    if (term.kind == TermKind::kTarget && term.time >= 0.0 &&
        !(report[t].max_violation <= o.target_tolerance))
      return false;
  }
  return true;
}

}  // namespace

bool MotionSolverOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (max_iterations < 0) return fail("max_iterations must be >= 0");
  if (!(initial_penalty > 0.0)) return fail("initial_penalty must be > 0");
  if (!(penalty_growth > 1.0)) return fail("penalty_growth must be > 1");
  if (max_penalty_stages < 1) return fail("max_penalty_stages must be >= 1");
  if (lbfgs_rank < 1) return fail("lbfgs_rank must be >= 1");
  if (!(lm_function_tolerance >= 0.0) || !std::isfinite(lm_function_tolerance))
    return fail("lm_function_tolerance must be finite and >= 0");
  if (!(lm_initial_damping > 0.0) || !std::isfinite(lm_initial_damping))
    return fail("lm_initial_damping must be finite and > 0");
  if (!(finite_difference_step > 0.0) || !std::isfinite(finite_difference_step))
    return fail("finite_difference_step must be finite and > 0");
  if (!(violation_tolerance >= 0.0) || !(target_tolerance >= 0.0))
    return fail("tolerances must be >= 0");
  return true;
}

MotionSolverSummary SolveMotion(MotionProblem* problem, const MotionSolverOptions& options,
                                VectorX* z) {
  std::string why;
  if (!options.IsValid(&why)) throw Error("motion solver options: " + why);
  if (z->size() != problem->num_variables())
    throw Error("motion solver: " + std::to_string(z->size()) + " variables given, " +
                std::to_string(problem->num_variables()) + " expected");
  const auto start = std::chrono::steady_clock::now();
  MotionSolverSummary summary;
  double rho = options.initial_penalty;
  for (int stage = 0; stage < options.max_penalty_stages; ++stage) {
    problem->options().penalty_weight = rho;
    if (options.method == MotionSolverMethod::kLevenbergMarquardt &&
        !options.finite_difference_gradient) {
      const StageResult r = LevenbergMarquardtStage(*problem, options, stage, z);
      summary.iterations += r.iterations;
      summary.final_cost = r.final_cost;
      summary.message = r.message;
      summary.iteration_cap_reached = r.capped;
    } else {
      ceres::GradientProblem gp(new Objective(*problem, options));
      ceres::GradientProblemSolver::Options so;
      so.line_search_direction_type = ceres::LBFGS;
      so.max_lbfgs_rank = options.lbfgs_rank;
      so.max_num_iterations = options.max_iterations;
      so.function_tolerance = options.function_tolerance;
      so.gradient_tolerance = options.gradient_tolerance;
      so.parameter_tolerance = options.parameter_tolerance;
      so.logging_type = ceres::SILENT;
      Progress progress(options, stage);
      so.callbacks.push_back(&progress);
      ceres::GradientProblemSolver::Summary s;
      ceres::Solve(so, gp, z->data(), &s);
      // Ceres' iterations include the starting point (iteration 0); none when it fails before
      // evaluating, and its final_cost is then -1, not a cost.
      summary.iterations += std::max(0, static_cast<int>(s.iterations.size()) - 1);
      summary.final_cost =
          s.iterations.empty() ? std::numeric_limits<double>::quiet_NaN() : s.final_cost;
      summary.message = std::string(ceres::TerminationTypeToString(s.termination_type))
                            .append(": ")
                            .append(s.message);
      summary.iteration_cap_reached =
          s.termination_type == ceres::NO_CONVERGENCE &&
          static_cast<int>(s.iterations.size()) - 1 >= options.max_iterations;
    }
    summary.stages = stage + 1;
    summary.penalty_weight = rho;
    summary.terms = problem->Report(*z);
    if (z->allFinite() && Satisfied(*problem, summary.terms, options)) {
      // Within tolerance, but a solve cut off by its iteration cap has not converged.
      summary.converged = !summary.iteration_cap_reached;
      break;
    }
    rho *= options.penalty_growth;
  }
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace motid
