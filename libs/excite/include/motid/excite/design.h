// Exciting-trajectory design: minimise a RegressorCriterion over the trajectory parameters with
// the robot's limits as penalties of a MotionProblem (Ceres L-BFGS), from several random feasible
// starts, and a baseline of random feasible trajectories of the same form (docs/excitation.md).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "motid/excite/criterion.h"
#include "motid/motion/problem.h"
#include "motid/motion/terms.h"

namespace motid {

/// Joint bound terms (kBounds at every sample) for the finite entries of the limits, each of
/// size nv: lower <= q <= upper, |qd| <= qd_max, |qdd| <= qdd_max, |tau| <= tau_max. Empty vectors
/// and infinite entries add no term. Names "q:<joint>", "qd:<joint>", "qdd:<joint>", "tau:<joint>".
std::vector<Term> JointLimitTerms(const Model& model, const VectorX& q_lower,
                                  const VectorX& q_upper, const VectorX& qd_max,
                                  const VectorX& qdd_max, const VectorX& tau_max);

/// The smallest margin over every bound term of `check` at trajectory parameters `params`:
/// min over terms of (the bound minus the quantity) on check's grid, in each term's units,
/// negative if a bound is violated; +infinity without bound terms. `worst_term`, if not null,
/// gets the index of that term (-1 without bound terms).
double WorstLimitMargin(const MotionProblem& check, const VectorX& params,
                        int* worst_term = nullptr);

/// rest + alpha (params - rest) for the largest alpha in [0, 1] (by bisection, to 1e-6) whose
/// trajectory meets every bound of `check` (margin >= 0). For trajectories affine in their
/// parameters, `rest` (the parameters of the motionless trajectory at the start posture) keeps
/// its position and scales velocities and accelerations by alpha. Throws motid::Error if the
/// rest trajectory itself violates a bound (naming the term). `alpha`, if not null, gets alpha.
VectorX ScaleToFeasible(const MotionProblem& check, const VectorX& rest, const VectorX& params,
                        double* alpha = nullptr);

struct ExcitationDesignOptions {
  int num_starts = 1;      ///< optimised starts (the best of the random feasible candidates)
  int num_baseline = 20;   ///< random feasible trajectories of the baseline
  std::uint64_t seed = 1;  ///< all random draws derive from it
  /// Random parameters are rest + random_scale * uniform(-1, 1) before scaling to feasibility.
  double random_scale = 1.0;
  int max_iterations = 200;  ///< L-BFGS iterations per penalty stage
  int lbfgs_rank = 20;
  double initial_penalty = 1e2;  ///< rho of the first stage
  double penalty_growth = 10.0;
  int max_penalty_stages = 4;
  /// Bounds tightened by this (quantity units) inside the penalty.
  double penalty_margin = 0.0;
  /// Starts optimised in parallel (TBB); 0: all hardware threads. Results do not depend on it.
  int num_threads = 0;
  /// Called after every iteration with (start, stage, iteration, cost), possibly from several
  /// threads at once; return false to stop that start.
  std::function<bool(int, int, int, double)> progress;
  /// Called as the random feasible candidates are drawn, with (candidates done, candidates in
  /// all), possibly from several threads at once; may be empty.
  std::function<void(int, int)> candidate_progress;
  bool IsValid(std::string* error) const;
};

/// One optimised start.
struct ExcitationStart {
  VectorX initial_params;
  /// The best feasible of the start and each penalty stage's optimum after ScaleToFeasible().
  VectorX params;
  CriterionValue initial, final;
  double worst_limit_margin = 0.0;
  double alpha = 1.0;       ///< ScaleToFeasible()'s alpha of the kept stage (1: feasible as is)
  bool kept_start = false;  ///< no stage's scaled optimum was better than the start
  int iterations = 0;
  int stages = 0;
  std::string message;
};

struct ExcitationDesign {
  VectorX params;  ///< the best feasible optimised trajectory
  CriterionValue value;
  double worst_limit_margin = 0.0;
  int best_start = 0;
  std::vector<ExcitationStart> starts;
  /// The best (by the criterion) of num_baseline random feasible trajectories.
  VectorX baseline_params;
  CriterionValue baseline;
  double baseline_worst_limit_margin = 0.0;
  double wall_time_s = 0.0;
};

/// What the design needs besides the criterion.
struct ExcitationProblem {
  /// The criterion on its grid (its trajectory is the one optimised).
  const RegressorCriterion* criterion = nullptr;
  /// Bound terms (JointLimitTerms(), point boxes, point distances) of the MotionProblem.
  std::vector<Term> terms;
  /// Grid of the penalty during optimisation, and the fine grid of the final check [s].
  VectorX penalty_times;
  VectorX check_times;
  /// Parameters of the motionless trajectory at the start posture.
  VectorX rest_params;
};

/// Random feasible candidates, the baseline and the optimised starts. Deterministic for a seed.
/// Throws motid::Error on invalid options or an infeasible rest posture.
ExcitationDesign DesignExcitation(const ExcitationProblem& problem,
                                  const ExcitationDesignOptions& options);

}  // namespace motid
