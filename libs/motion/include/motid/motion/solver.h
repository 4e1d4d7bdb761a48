// Solving a MotionProblem with the constraints as penalties (paper Sec. V), raising the penalty
// weight until they hold: by Levenberg-Marquardt on the Gauss-Newton normal equations of the
// squared residuals (MotionProblem::EvaluateNormalEquations), or by quasi-Newton (Ceres
// GradientProblemSolver, L-BFGS) on the objective and its gradient.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "motid/motion/problem.h"

namespace motid {

/// The minimiser of each penalty stage. On the Sec. V example (data/examples/spherical5.yaml)
/// Levenberg-Marquardt needs ~40 times fewer iterations than L-BFGS for the same cost, but its
/// iterations are ~100 times dearer on the 1 ms grid and it still takes hundreds of them there
/// (a flat penalty landscape), so L-BFGS stays the default; see docs/design/motion-solver.md.
enum class MotionSolverMethod {
  /// Levenberg-Marquardt steps on the Gauss-Newton model 2 J^T J of the squared residuals, with
  /// Marquardt's diagonal scaling: few iterations, each costing the CMTM Jacobians of every
  /// sample and a dense Cholesky factorisation of size num_variables.
  kLevenbergMarquardt,
  /// L-BFGS (Ceres) on the objective and its gradient: cheap iterations, many of them.
  kLbfgs,
};

struct MotionSolverOptions {
  MotionSolverMethod method = MotionSolverMethod::kLbfgs;
  int max_iterations = 2000;  ///< per penalty stage
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-12;
  int lbfgs_rank = 20;  ///< L-BFGS only
  /// Levenberg-Marquardt only: a stage ends when an accepted step lowers the objective by less
  /// than this fraction of it (function_tolerance, meant for L-BFGS, is far tighter).
  double lm_function_tolerance = 1e-9;
  double lm_initial_damping = 1e-4;  ///< the first lambda, relative to diag(J^T J)
  double initial_penalty = 1e2;      ///< rho of the first stage
  double penalty_growth = 10.0;      ///< rho multiplied by this between stages
  int max_penalty_stages = 6;
  /// Stop raising rho once every bound term's violation is at most this [quantity units] and
  /// every point target term (with a time) is within target_tolerance.
  double violation_tolerance = 0.0;
  double target_tolerance = 1e-3;
  /// Gradient by central differences of the objective (step `finite_difference_step` on each
  /// variable) instead of the analytical CMTM chain of Eq. 2: for comparisons and checks only, it
  /// costs 2 * num_variables objective evaluations per gradient. Always solved by L-BFGS.
  bool finite_difference_gradient = false;
  double finite_difference_step = 1e-6;
  /// Called after every iteration with (stage, iteration, cost); return false to stop.
  std::function<bool(int, int, double)> progress;
  bool IsValid(std::string* error) const;
};

struct MotionSolverSummary {
  /// Constraints and targets within their tolerances, and the last stage stopped by a tolerance
  /// rather than by max_iterations.
  bool converged = false;
  bool iteration_cap_reached = false;  ///< the last stage stopped at max_iterations
  int iterations = 0;                  ///< total over stages
  int stages = 0;
  double final_cost = 0.0;  ///< objective at the final rho; NaN if it was never evaluated
  double penalty_weight = 0.0;
  double wall_time_s = 0.0;
  std::string message;  ///< why the last stage stopped (Ceres' termination type and message)
  std::vector<TermReport> terms;
};

/// Minimises problem from z (num_variables), in place. Throws motid::Error on invalid options.
MotionSolverSummary SolveMotion(MotionProblem* problem, const MotionSolverOptions& options,
                                VectorX* z);

}  // namespace motid
