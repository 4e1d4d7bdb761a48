#include "motid/ident/estimation.h"

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/QR>
#include <Eigen/SVD>

#include "motid/core/error.h"

namespace motid {

namespace {

// The upper-triangular factor R (cols x cols) of W = Q R, and Q^T tau in `z`.
void Factor(const Eigen::Ref<const MatrixX>& W, const Eigen::Ref<const VectorX>& tau, MatrixX* R,
            VectorX* z) {
  const int p = static_cast<int>(W.cols());
  MatrixX A(W.rows(), p + 1);
  A.leftCols(p) = W;
  A.col(p) = tau;
  Eigen::HouseholderQR<Eigen::Ref<MatrixX>> qr(A);
  *R = qr.matrixQR().topLeftCorner(p, p).triangularView<Eigen::Upper>();
  *z = qr.matrixQR().col(p).head(p);
}

double ConditionOfTriangle(const MatrixX& R) {
  const Eigen::JacobiSVD<MatrixX> svd(R);
  const VectorX& s = svd.singularValues();
  if (s.size() == 0) return 1.0;
  const double smin = s[s.size() - 1];
  return smin > 0.0 ? s[0] / smin : std::numeric_limits<double>::infinity();
}

}  // namespace

double ConditionNumber(const Eigen::Ref<const MatrixX>& W) {
  if (W.rows() < W.cols()) return std::numeric_limits<double>::infinity();
  MatrixX R;
  VectorX z;
  Factor(W, VectorX::Zero(W.rows()), &R, &z);
  return ConditionOfTriangle(R);
}

VectorX RmsPerChannel(const Eigen::Ref<const VectorX>& x, int channels) {
  VectorX rms = VectorX::Zero(channels);
  const Eigen::Index samples = x.size() / channels;
  if (samples == 0) return rms;
  for (Eigen::Index s = 0; s < samples; ++s)
    rms += x.segment(s * channels, channels).array().square().matrix();
  return (rms / static_cast<double>(samples)).cwiseSqrt();
}

LeastSquaresResult SolveLeastSquares(const Eigen::Ref<const MatrixX>& W,
                                     const Eigen::Ref<const VectorX>& tau, int channels,
                                     const LeastSquaresOptions& options) {
  const Eigen::Index m = W.rows();
  const int p = static_cast<int>(W.cols());
  if (channels < 1 || m % channels != 0 || tau.size() != m)
    throw Error("least squares: " + std::to_string(m) + " regressor rows and " +
                std::to_string(tau.size()) + " measurements do not form samples of " +
                std::to_string(channels) + " channels");
  if (m <= p)
    throw Error("least squares: too few samples: " + std::to_string(m / channels) +
                " samples give " + std::to_string(m) + " equations for " + std::to_string(p) +
                " parameters");
  if (!W.allFinite() || !tau.allFinite())
    throw Error("least squares: the regressor or the measurements have non-finite entries");

  LeastSquaresResult out;
  MatrixX R;
  VectorX z;
  Factor(W, tau, &R, &z);
  out.condition_number = ConditionOfTriangle(R);
  {
    const Eigen::JacobiSVD<MatrixX> svd(R);
    const VectorX& s = svd.singularValues();
    int rank = 0;
    for (int k = 0; k < s.size(); ++k) rank += s[k] > 1e-10 * s[0];
    if (rank < p)
      throw Error("least squares: the data do not excite the parameters: numerical rank " +
                  std::to_string(rank) + " for " + std::to_string(p) +
                  " base parameters (condition number " + std::to_string(out.condition_number) +
                  ")");
  }
  VectorX beta = R.triangularView<Eigen::Upper>().solve(z);
  VectorX residual = tau - W * beta;
  const double dof = static_cast<double>(m - p);
  // Per-channel noise from the OLS residuals, corrected by m / (m - p) for the fitted parameters.
  out.channel_sigma =
      (RmsPerChannel(residual, channels).array().square() * (static_cast<double>(m) / dof))
          .sqrt()
          .matrix();
  MatrixX Rinv = MatrixX::Identity(p, p);
  if (options.weighted) {
    VectorX w(channels);
    for (int j = 0; j < channels; ++j)
      w[j] = out.channel_sigma[j] > 0.0 ? 1.0 / out.channel_sigma[j] : 1.0;
    MatrixX Ww = W;
    VectorX tw = tau;
    for (Eigen::Index r = 0; r < m; ++r) {
      Ww.row(r) *= w[r % channels];
      tw[r] *= w[r % channels];
    }
    MatrixX Rw;
    VectorX zw;
    Factor(Ww, tw, &Rw, &zw);
    beta = Rw.triangularView<Eigen::Upper>().solve(zw);
    residual = tau - W * beta;
    Rw.triangularView<Eigen::Upper>().solveInPlace(Rinv);
    out.covariance = Rinv * Rinv.transpose();
  } else {
    R.triangularView<Eigen::Upper>().solveInPlace(Rinv);
    const double sigma2 = residual.squaredNorm() / dof;
    out.covariance = sigma2 * (Rinv * Rinv.transpose());
  }
  out.beta = beta;
  out.std_dev = out.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  out.relative_std_percent.resize(p);
  for (int k = 0; k < p; ++k)
    out.relative_std_percent[k] = beta[k] != 0.0 ? 100.0 * out.std_dev[k] / std::abs(beta[k])
                                                 : std::numeric_limits<double>::infinity();
  const double tau_norm = tau.norm();
  out.relative_error = tau_norm > 0.0 ? residual.norm() / tau_norm : residual.norm();
  out.rms_residual = RmsPerChannel(residual, channels);
  out.rms_measured = RmsPerChannel(tau, channels);
  return out;
}

}  // namespace motid
