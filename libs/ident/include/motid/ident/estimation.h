// Least-squares estimation of base parameters from a stacked regressor: ordinary and weighted
// least squares, their covariance and relative standard deviations, the condition number
// (docs/identification.md).
#pragma once

#include <Eigen/Core>

#include "motid/spatial/types.h"

namespace motid {

/// A stacked system W beta = tau: `channels` rows per sample (the joints, or the 6 base rows),
/// rows sample-major (row s * channels + j is channel j of sample s).
struct LeastSquaresOptions {
  /// Weighted least squares: each channel's rows are divided by its noise standard deviation,
  /// estimated from the residuals of a first ordinary solve.
  bool weighted = false;
};

struct LeastSquaresResult {
  VectorX beta;                  ///< estimate (r)
  MatrixX covariance;            ///< r x r, sigma^2 (W^T W)^-1 (OLS) or (W^T S^-1 W)^-1 (WLS)
  VectorX std_dev;               ///< sqrt of the covariance diagonal
  VectorX relative_std_percent;  ///< 100 std_dev / |beta| (infinite where beta == 0)
  VectorX channel_sigma;         ///< per-channel noise standard deviation from OLS residuals
  double condition_number = 0;   ///< of W (unweighted), largest / smallest singular value
  double relative_error = 0;     ///< ||tau - W beta|| / ||tau||
  VectorX rms_residual;          ///< per channel, sqrt(mean((tau - W beta)^2))
  VectorX rms_measured;          ///< per channel, sqrt(mean(tau^2))
};

/// Largest over smallest singular value of W (infinite for a rank-deficient W).
double ConditionNumber(const Eigen::Ref<const MatrixX>& W);

/// Per-channel root mean square of a sample-major stacked vector.
VectorX RmsPerChannel(const Eigen::Ref<const VectorX>& x, int channels);

/// Solves W beta = tau in the least-squares sense. Throws motid::Error if the system has fewer
/// rows than columns, non-finite entries, a row count that is not a multiple of `channels`, or is
/// rank deficient (the data do not excite every column; the message gives the numerical rank).
LeastSquaresResult SolveLeastSquares(const Eigen::Ref<const MatrixX>& W,
                                     const Eigen::Ref<const VectorX>& tau, int channels,
                                     const LeastSquaresOptions& options = {});

}  // namespace motid
