// The motion optimization of `motid optimize` as one call: a B-spline trajectory on a uniform time
// grid, a first guess through waypoints, the penalty continuation on the bounds
// (SolveMotionWithContinuation), then the sampled result and its measures (target errors, torque
// over limit, link distances, boundary rates), and the members of its JSON summary.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "motid/bspline/bspline_trajectory.h"
#include "motid/core/json_writer.h"
#include "motid/motion/continuation.h"
#include "motid/motion/problem.h"
#include "motid/motion/solver.h"

namespace motid {

/// A joint configuration the first guess passes through at `time` [s].
struct MotionWaypoint {
  double time = 0.0;
  VectorX q;  ///< nv
};

/// One iteration of a solve of OptimizeMotion(), for its progress.
struct MotionIteration {
  int solve = 0;       ///< index of the solve (continuation steps, then the final bounds)
  int num_solves = 1;  ///< the number of solves
  int stage = 0;       ///< penalty stage within the solve, from 0
  int iteration = 0;   ///< iteration within the stage
  double cost = 0.0;
};

/// Choices for OptimizeMotion().
struct OptimizeMotionOptions {
  BSplineOptions spline;
  /// Waypoints in time order, joined by smooth steps (zero velocity at each waypoint) and fitted
  /// by least squares; empty: the anchors alone (all parameters zero).
  std::vector<MotionWaypoint> guess;
  double step = 0.001;       ///< [s] of the final grid
  double coarse_step = 0.0;  ///< [s] of the continuation steps' grid; 0: the final grid
  std::vector<Term> terms;
  std::vector<std::vector<double>> bound_scales;  ///< MotionContinuationOptions::bound_scales
  MotionProblemOptions problem_options;
  MotionSolverOptions step_solver, final_solver;
  int progress_every = 1;  ///< a progress line every this many iterations; 0: none
  /// Receives the progress lines ("solve 1/3 on 101 samples (continuation step)", ...); may be
  /// empty. Called from the thread that calls OptimizeMotion().
  std::function<void(const std::string&)> progress;
  /// When set, receives every iteration instead of the iteration lines of `progress` (which
  /// still gets the others); called from the thread that calls OptimizeMotion().
  std::function<void(const MotionIteration&)> on_iteration;

  /// False (with the reason in `why`) for steps that are not finite and positive, waypoints of
  /// the wrong size or out of time order.
  bool IsValid(int nv, std::string* why) const;
};

/// The measures of a solved motion against its terms.
struct MotionMeasures {
  struct Target {
    std::string name;
    double time = 0.0, error = 0.0;  ///< [s], [m]
  };
  std::vector<Target> targets;  ///< timed point-position targets, in time order
  double max_abs_tau_over_limit = 0.0;
  double min_link_distance;  ///< [m], +inf without distance bounds
  double distance_bound;     ///< [m], the largest lower distance bound, -inf without
  double boundary_qd = 0.0, boundary_qdd = 0.0;  ///< max |qd|, |qdd| at the first and last sample
  bool bounds_met = true;
  double worst_bound_violation;
};

/// What OptimizeMotion() found.
struct OptimizeMotionResult {
  VectorX times;            ///< K samples of the final grid [s]
  VectorX z;                ///< the optimized variables of the MotionProblem
  VectorX parameters;       ///< trajectory parameters decoded from z
  MatrixX anchors;          ///< the free anchors decoded from z
  MatrixX coefficients;     ///< control points, one row per basis (eliminated ones included) x nv
  MatrixX q, qd, qdd, tau;  ///< K x nv each
  MotionContinuationSummary summary;
  std::vector<TermReport> report;  ///< per term, of the final grid and bounds
  MotionMeasures measures;
  bool targets_met = true;  ///< every timed target within final_solver.target_tolerance
  bool success = false;     ///< bounds and targets met
};

/// Solves the motion problem of `options` for `model`. Throws motid::Error on invalid options and
/// ComputationError when the optimized trajectory is not finite.
OptimizeMotionResult OptimizeMotion(const Model& model, const OptimizeMotionOptions& options);

/// Writes the members of the summary of `result` into the open JSON object of `json`: success,
/// target errors, torque and distance measures, iterations, cost, grid, solves and terms.
void WriteMotionSummaryMembers(const OptimizeMotionOptions& options,
                               const OptimizeMotionResult& result, JsonWriter* json);

}  // namespace motid
