// Base parameters: the identifiable combinations of the standard parameters, found numerically
// from a regressor stacked over many samples (docs/identification.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "motid/ident/regressor.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace motid {

struct BaseParameterOptions {
  /// A column is independent of the columns chosen before it when its residual norm after the
  /// Householder reflections exceeds `tolerance` times its own norm; columns whose norm is below
  /// `tolerance` times the largest column norm are zero (unidentifiable).
  double tolerance = 1e-7;
  /// Coefficients of the combinations below this magnitude are set to zero.
  double zero_coefficient = 1e-9;
};

/// The map from the p standard parameters phi to the r base parameters beta = K phi, with
/// W phi = W_base beta for every stacked regressor W, W_base = W(:, independent).
struct BaseParameters {
  std::vector<int> independent;             ///< r standard columns kept (increasing)
  std::vector<int> dependent;               ///< the other non-zero columns (increasing)
  std::vector<int> zero;                    ///< columns that never affect the torques
  MatrixX K;                                ///< r x p; K(:, independent) is the identity
  std::vector<std::string> standard_names;  ///< p names of the standard parameters
  /// r readable combinations, e.g. "link_2.Izz + 0.09*link_3.m + 0.3*link_3.mcx".
  std::vector<std::string> expressions;

  int rank() const { return static_cast<int>(independent.size()); }
  int num_standard() const { return static_cast<int>(K.cols()); }
  /// beta = K phi.
  VectorX ToBase(const Eigen::Ref<const VectorX>& phi) const { return K * phi; }
  /// The columns of the independent parameters of a (stacked) regressor.
  MatrixX BaseRegressor(const Eigen::Ref<const MatrixX>& Y) const;
  /// A standard vector with the base parameters `beta` whose dependent (and zero) entries are
  /// those of `phi_fixed` (e.g. a prior): K result == beta.
  VectorX ToStandard(const Eigen::Ref<const VectorX>& beta,
                     const Eigen::Ref<const VectorX>& phi_fixed) const;
};

/// The order in which columns are offered as pivots: link by link, within a link
/// [Ixx, Ixy, Ixz, Iyz, Izz, mcx, mcy, Iyy, mcz, m], then the joint terms. Parameters of outer
/// links and m, mcz, Iyy come last, so they are the ones regrouped into the inner links' Izz, Ixx,
/// mcx ... (the classical form for joints about z; valid for any axis).
std::vector<int> PreferredPivotOrder(const Model& model, const RegressorOptions& options);

/// Base parameters of a stacked regressor W (rows: samples x channels, p columns) by a Householder
/// QR with column pivoting in which the pivot is the first column of `order` (default: 0 .. p-1)
/// that is independent of the pivots before it (BaseParameterOptions::tolerance).
BaseParameters ComputeBaseParameters(const Eigen::Ref<const MatrixX>& W,
                                     const std::vector<std::string>& names,
                                     const std::vector<int>& order = {},
                                     const BaseParameterOptions& options = {});

/// Random states for base-parameter analysis: revolute angles uniform in [-pi, pi], prismatic
/// positions in [-1, 1] m, rotation vectors of random direction and angle below 3, velocities and
/// accelerations in [-2, 2], from `seed`.
void RandomIdentificationState(const Model& model, std::uint64_t seed, VectorX* q, VectorX* qd,
                               VectorX* qdd);

/// The regressor stacked over `num_samples` random states (num_samples * nv rows, sample-major).
/// If `rows` is not empty only those rows of each sample's regressor are kept (e.g. 0..5 for the
/// free base of a floating model).
MatrixX StackRandomRegressor(const Model& model, const RegressorOptions& options, int num_samples,
                             std::uint64_t seed, const std::vector<int>& rows = {});

/// Base parameters of a model's regressor from `num_samples` random states with the preferred
/// pivot order (and only `rows` of each sample, if given).
BaseParameters ComputeBaseParameters(const Model& model, const RegressorOptions& options,
                                     int num_samples = 100, std::uint64_t seed = 1,
                                     const std::vector<int>& rows = {},
                                     const BaseParameterOptions& base_options = {});

}  // namespace motid
