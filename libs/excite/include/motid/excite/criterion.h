// Identification criteria of an excitation trajectory: the singular values of the base regressor
// stacked over a time grid, and their analytical gradient with respect to the trajectory
// parameters (docs/excitation.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "motid/bspline/joint_trajectory.h"
#include "motid/bspline/trajectory_grid.h"
#include "motid/ident/regressor.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace motid {

/// What the excitation design minimises, from the singular values s_1 >= .. >= s_r of the
/// stacked base regressor W_b.
enum class ExcitationCriterion {
  kConditionNumber,  ///< s_1 / s_r
  kLogDeterminant,   ///< -log det(W_b^T W_b) = -sum log s_i^2 (D-optimality)
  kCombined,         ///< s_1 / s_r + c / s_r
};

/// "condition_number", "log_determinant", "combined".
std::string CriterionName(ExcitationCriterion criterion);
/// Inverse of CriterionName(); false for an unknown name.
bool ParseCriterion(const std::string& name, ExcitationCriterion* criterion);

struct CriterionOptions {
  ExcitationCriterion criterion = ExcitationCriterion::kConditionNumber;
  /// c of kCombined, in the units of s_r (those of the regressor: N m per parameter unit).
  double combined_weight = 1.0;
  bool IsValid(std::string* error) const;
};

/// The singular-value summary of one stacked base regressor.
struct CriterionValue {
  double value = 0.0;             ///< the criterion (what is minimised)
  double condition_number = 0.0;  ///< s_1 / s_r
  double sigma_max = 0.0;         ///< s_1
  double sigma_min = 0.0;         ///< s_r
  double log_determinant = 0.0;   ///< sum log s_i^2
};

/// A criterion of the base regressor W_b stacked over the samples t_k of a trajectory (rows
/// sample-major, nv per sample: row k nv + j is joint j at t_k), as a function of the trajectory
/// parameters a.
///
/// Gradient: for a singular triple (s, u, v) of W_b, ds = u^T dW_b v = sum_k u_k^T dY_b(x_k) v.
/// The inertial columns of Y are inverse dynamics with a unit parameter vector, so
/// u_k^T Y_b(x) v = u_k^T tau(x; phi = E v) and its derivative with respect to x_k = (q, qd, qdd)
/// is one O(N) torque-Jacobian-transpose product with the model's inertias replaced by E v (E
/// scatters the base vector into the standard positions; zero elsewhere). The joint-term columns
/// (fv qd, fc tanh(qd / eps), fo, Ia qdd) are differentiated in closed form. Then
/// df/da = sum_i df/ds_i ds_i/da, chained through the trajectory's dx/da (TrajectoryGrid).
/// The condition number and the combined criterion need two singular triples, the
/// log-determinant all r of them.
///
/// Evaluate() is const and thread-safe (each call allocates its own workspace).
class RegressorCriterion {
 public:
  /// @param base_columns  the independent standard columns (BaseParameters::independent), each
  ///   in [0, NumRegressorColumns(model, regressor)).
  /// @param times  the grid [s], inside the trajectory's span.
  /// Throws motid::Error on invalid options or columns.
  RegressorCriterion(const Model& model, std::shared_ptr<const JointTrajectory> trajectory,
                     const VectorX& times, const RegressorOptions& regressor,
                     std::vector<int> base_columns, const CriterionOptions& options = {});

  const Model& model() const { return model_; }
  const JointTrajectory& trajectory() const { return *trajectory_; }
  const std::shared_ptr<const JointTrajectory>& shared_trajectory() const { return trajectory_; }
  const TrajectoryGrid& grid() const { return grid_; }
  const CriterionOptions& options() const { return options_; }
  const std::vector<int>& base_columns() const { return base_columns_; }
  int num_parameters() const { return trajectory_->num_parameters(); }

  /// The stacked base regressor (num_samples nv x r) of trajectory parameters `params`.
  MatrixX StackedBaseRegressor(const VectorX& params) const;

  /// The criterion at `params`; its gradient (num_parameters) when `gradient` is not null and the
  /// singular-value summary when `value` is not null. Returns +infinity for a rank-deficient W_b
  /// (the gradient is then zero).
  double Evaluate(const VectorX& params, VectorX* gradient, CriterionValue* value = nullptr) const;

 private:
  const Model& model_;
  std::shared_ptr<const JointTrajectory> trajectory_;
  TrajectoryGrid grid_;
  RegressorOptions regressor_;
  std::vector<int> base_columns_;
  CriterionOptions options_;
  int num_inertial_ = 0;  // 10 num_links
  std::vector<JointTerm> joint_terms_;
};

}  // namespace motid
