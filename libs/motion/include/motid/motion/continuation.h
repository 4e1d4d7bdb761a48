// Continuation (homotopy) on the bounds of a motion-optimization problem: the problem is solved a
// number of times with some bounds relaxed by factors that shrink to 1, each solve starting from
// the previous result, on a coarse time grid; a last solve with the true bounds on the final grid
// polishes the result. A hard limit that the initial guess violates badly (the paper's
// |tau_1k| < 0.1 of Sec. V, where the arm must reorient itself with nearly zero angular momentum)
// is then approached through a sequence of neighbouring problems instead of at once.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "motid/motion/problem.h"
#include "motid/motion/solver.h"

namespace motid {

struct MotionContinuationOptions {
  /// Per term, in the order of the terms: the factors its bounds (lower and upper) are multiplied
  /// by at the continuation steps, meant for limits symmetric about zero (factors > 1 widen them);
  /// the term's weight is divided by the factor squared, so that a violation costs the same
  /// relative to the bound in use.
  /// An empty list (or a term without an entry) keeps the term's bounds; a list shorter than the
  /// longest is padded with 1. Factors must be finite and positive.
  std::vector<std::vector<double>> bound_scales;
  /// The grid of the continuation steps; empty: the final grid.
  VectorX coarse_times;
  MotionSolverOptions step_solver;   ///< solver settings of the continuation steps
  MotionSolverOptions final_solver;  ///< solver settings of the final solve
  /// Called before each solve with (index, number of solves, samples of its grid); the final solve
  /// has index number - 1.
  std::function<void(int, int, int)> on_step;
  bool IsValid(int num_terms, std::string* error) const;
};

struct MotionContinuationSummary {
  /// The continuation steps, then the final solve (with the true bounds on the final grid).
  std::vector<MotionSolverSummary> solves;
  int iterations = 0;  ///< over all solves
  double wall_time_s = 0.0;
  /// The final solve; its term reports are those of the final grid and bounds.
  const MotionSolverSummary& final_solve() const { return solves.back(); }
};

/// Minimises the problem (model, trajectory, times, terms, problem_options) from z in place, by
/// continuation on the bounds as set by `options`. Throws motid::Error on invalid options.
MotionContinuationSummary SolveMotionWithContinuation(
    const Model& model, const std::shared_ptr<const JointTrajectory>& trajectory,
    const VectorX& times, const std::vector<Term>& terms,
    const MotionProblemOptions& problem_options, const MotionContinuationOptions& options,
    VectorX* z);

}  // namespace motid
