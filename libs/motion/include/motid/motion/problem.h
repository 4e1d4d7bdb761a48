// A motion-optimization problem on a fixed time grid (paper Sec. II): the trajectory parameters a
// of a JointTrajectory, the physical quantities y_ij of the model at the samples t_j, and costs and
// constraints built from them. The gradient follows Eq. 2: dh/da = sum dh/dy dy/dx dx/da, with
// dy/dx from the CMTM Jacobians (no finite differences).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "motid/bspline/joint_trajectory.h"
#include "motid/model/model.h"
#include "motid/motion/terms.h"

namespace motid {

namespace internal {
struct MotionWorkspace;
}  // namespace internal

/// The value of each term on the grid, for reports.
struct TermReport {
  std::string name;
  double cost = 0.0;  ///< contribution to the objective (targets and penalties)
  /// Bounds: the largest of y - upper and lower - y over the samples (negative: satisfied with
  /// that margin) [quantity units]; targets: the largest |y - target| component.
  double max_violation = 0.0;
  double worst_time = 0.0;                  ///< time of that value [s]
  double min_value = 0.0, max_value = 0.0;  ///< extremes of the quantity over the samples used
};

/// Options of MotionProblem.
struct MotionProblemOptions {
  /// Penalty weight rho of the bound constraints: rho * sum max(0, violation)^2 dt.
  double penalty_weight = 1.0;
  /// Bounds are tightened by this margin (in the quantity's units) inside the penalty, so that
  /// the slightly violating optimum of an exterior penalty lands inside the true bounds.
  double penalty_margin = 0.0;
  /// Anchors of the trajectory (columns of anchor_values()) that are decision variables too,
  /// e.g. the end posture of a rest-to-rest motion whose final joint values are free.
  std::vector<int> free_anchors;
  /// Samples evaluated in parallel chunks; 0: all hardware threads.
  int num_threads = 0;
};

/// The objective c(Y) + penalties(g_k(Y)) of Eq. 1 as a function of the decision vector
/// z = [trajectory parameters; free anchor values (dof each)]. Thread-safe evaluation with
/// per-chunk workspaces; the result does not depend on the number of threads.
class MotionProblem {
 public:
  /// @param times  the grid t_j [s], inside the trajectory's span.
  MotionProblem(const Model& model, std::shared_ptr<const JointTrajectory> trajectory,
                const VectorX& times, std::vector<Term> terms, MotionProblemOptions options = {});
  ~MotionProblem();

  int num_variables() const;
  const Model& model() const { return model_; }
  const JointTrajectory& trajectory() const { return *trajectory_; }
  const VectorX& times() const { return times_; }
  const std::vector<Term>& terms() const { return terms_; }
  MotionProblemOptions& options() { return options_; }

  /// The decision vector for trajectory parameters `params` and the current anchor values.
  VectorX InitialVariables(const VectorX& params) const;
  /// Trajectory parameters and anchor values (dof x num_anchors) encoded in z.
  void Decode(const VectorX& z, VectorX* params, MatrixX* anchors) const;

  /// Objective value; the gradient (num_variables) too when `gradient` is not null.
  double Evaluate(const VectorX& z, VectorX* gradient) const;

  /// The Gauss-Newton model of the objective, a sum of squared residuals r (targets
  /// sqrt(weight dt) (y - target), bound terms sqrt(rho weight dt) times the violation of the
  /// tightened bound): returns the objective sum r^2 and sets gradient = 2 J^T r (num_variables)
  /// and hessian = 2 J^T J (num_variables square, symmetric), J = dr/dz by the CMTM Jacobians
  /// and the trajectory weights (Eq. 2). The result does not depend on the number of threads.
  double EvaluateNormalEquations(const VectorX& z, VectorX* gradient, MatrixX* hessian) const;

  /// Per-term values on the grid (with the current penalty settings), in the order of terms().
  std::vector<TermReport> Report(const VectorX& z) const;

  /// q, qd, qdd and tau at every sample (each samples x nv).
  void Sample(const VectorX& z, MatrixX* q, MatrixX* qd, MatrixX* qdd, MatrixX* tau) const;

 private:
  MatrixX AnchorValues(const VectorX& z) const;
  void SampleCoordinates(const VectorX& z, const MatrixX& anchors, int k,
                         internal::MotionWorkspace* w) const;
  double NormalEquationsChunk(const VectorX& z, int begin, int end, VectorX* gradient,
                              MatrixX* hessian, internal::MotionWorkspace* w) const;
  double EvaluateChunk(const VectorX& z, int begin, int end, VectorX* gradient,
                       internal::MotionWorkspace* w, std::vector<TermReport>* report) const;

  const Model& model_;
  std::shared_ptr<const JointTrajectory> trajectory_;
  VectorX times_;
  VectorX dt_;  // quadrature weights of the samples [s]
  std::vector<Term> terms_;
  MotionProblemOptions options_;
  std::vector<SampleWeights> weights_;          // per sample
  std::vector<std::vector<int>> sample_terms_;  // per sample: indices of terms active there
  bool needs_kinematics_ = false;               // true-acceleration quantities present
  bool needs_dynamics_ = false;
};

}  // namespace motid
