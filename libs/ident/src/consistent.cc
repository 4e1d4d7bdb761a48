#include "motid/ident/consistent.h"

#include <cmath>
#include <memory>
#include <vector>

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "motid/core/error.h"

namespace motid {

Matrix4 PseudoInertia(const Vector10& phi) {
  Matrix3 I;
  I << phi[4], phi[5], phi[6], phi[5], phi[7], phi[8], phi[6], phi[8], phi[9];
  Matrix4 J;
  J.topLeftCorner<3, 3>() = 0.5 * I.trace() * Matrix3::Identity() - I;
  J.topRightCorner<3, 1>() = phi.segment<3>(1);
  J.bottomLeftCorner<1, 3>() = phi.segment<3>(1).transpose();
  J(3, 3) = phi[0];
  return J;
}

bool IsPhysicallyConsistent(const Vector10& phi, double tolerance) {
  if (!phi.allFinite()) return false;
  const Eigen::SelfAdjointEigenSolver<Matrix4> eig(PseudoInertia(phi));
  const Eigen::Vector4d& e = eig.eigenvalues();
  return e[0] > tolerance * std::max(e[3], 0.0) && e[0] > 0.0;
}

template <typename T>
void LogCholeskyToParameters(const T* theta, T* phi) {
  using std::exp;
  // u = U / e^alpha, J = e^(2 alpha) u u^T: m = e^(2a), h = e^(2a) t,
  // Sigma = e^(2a) (u3 u3^T + t t^T) with u3 the upper 3x3 block, Io = tr(Sigma) E - Sigma.
  const T e2a = exp(T(2) * theta[0]);
  const T u11 = exp(theta[1]), u22 = exp(theta[2]), u33 = exp(theta[3]);
  const T s12 = theta[4], s23 = theta[5], s13 = theta[6];
  const T t1 = theta[7], t2 = theta[8], t3 = theta[9];
  // Rows of u3: [u11 s12 s13], [0 u22 s23], [0 0 u33].
  const T S11 = u11 * u11 + s12 * s12 + s13 * s13 + t1 * t1;
  const T S12 = s12 * u22 + s13 * s23 + t1 * t2;
  const T S13 = s13 * u33 + t1 * t3;
  const T S22 = u22 * u22 + s23 * s23 + t2 * t2;
  const T S23 = s23 * u33 + t2 * t3;
  const T S33 = u33 * u33 + t3 * t3;
  const T tr = S11 + S22 + S33;
  phi[0] = e2a;
  phi[1] = e2a * t1;
  phi[2] = e2a * t2;
  phi[3] = e2a * t3;
  phi[4] = e2a * (tr - S11);
  phi[5] = -e2a * S12;
  phi[6] = -e2a * S13;
  phi[7] = e2a * (tr - S22);
  phi[8] = -e2a * S23;
  phi[9] = e2a * (tr - S33);
}

template void LogCholeskyToParameters<double>(const double*, double*);
// The Jet the solver differentiates with (and its test).
template void LogCholeskyToParameters<ceres::Jet<double, 10>>(const ceres::Jet<double, 10>*,
                                                              ceres::Jet<double, 10>*);

Vector10 LogCholeskyToParameters(const Vector10& theta) {
  Vector10 phi;
  LogCholeskyToParameters(theta.data(), phi.data());
  return phi;
}

Vector10 ParametersToLogCholesky(const Vector10& phi) {
  // U U^T = J with U upper triangular: reverse the order, take the lower Cholesky factor L of
  // P J P, then U = P L P.
  const Matrix4 J = PseudoInertia(phi);
  const Matrix4 P = Matrix4::Identity().rowwise().reverse();
  const Eigen::LLT<Matrix4> llt(P * J * P);
  if (llt.info() != Eigen::Success || !phi.allFinite())
    throw Error("the pseudo-inertia of the parameters is not positive definite");
  const Matrix4 U = P * Matrix4(llt.matrixL()) * P;
  const double ea = U(3, 3);
  const Matrix4 u = U / ea;
  Vector10 theta;
  theta << std::log(ea), std::log(u(0, 0)), std::log(u(1, 1)), std::log(u(2, 2)), u(0, 1), u(1, 2),
      u(0, 2), u(0, 3), u(1, 3), u(2, 3);
  return theta;
}

namespace {

// Residuals R phi(theta) - z of the triangular least-squares system, with the Jacobian of each
// link's phi(theta) from forward-mode Jets.
class DataCost final : public ceres::CostFunction {
 public:
  DataCost(const MatrixX* R, const VectorX* z, int num_links, int num_extra)
      : R_(R), z_(z), num_links_(num_links), num_extra_(num_extra) {
    set_num_residuals(static_cast<int>(R->rows()));
    for (int l = 0; l < num_links; ++l) mutable_parameter_block_sizes()->push_back(10);
    if (num_extra > 0) mutable_parameter_block_sizes()->push_back(num_extra);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    using Jet = ceres::Jet<double, 10>;
    const MatrixX& R = *R_;
    const int nr = static_cast<int>(R.rows());
    Eigen::Map<VectorX> res(residuals, nr);
    res = -*z_;
    for (int l = 0; l < num_links_; ++l) {
      Jet theta[10], phi[10];
      for (int k = 0; k < 10; ++k) theta[k] = Jet(parameters[l][k], k);
      LogCholeskyToParameters(theta, phi);
      Eigen::Matrix<double, 10, 1> value;
      Eigen::Matrix<double, 10, 10> dphi;
      for (int k = 0; k < 10; ++k) {
        value[k] = phi[k].a;
        dphi.row(k) = phi[k].v.transpose();
      }
      if (!value.allFinite()) return false;
      res.noalias() += R.middleCols<10>(10 * l) * value;
      if (jacobians && jacobians[l]) {
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 10, Eigen::RowMajor>> J(jacobians[l], nr,
                                                                                 10);
        J.noalias() = R.middleCols<10>(10 * l) * dphi;
      }
    }
    if (num_extra_ > 0) {
      Eigen::Map<const VectorX> x(parameters[num_links_], num_extra_);
      res.noalias() += R.rightCols(num_extra_) * x;
      if (jacobians && jacobians[num_links_]) {
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(
            jacobians[num_links_], nr, num_extra_);
        J = R.rightCols(num_extra_);
      }
    }
    return res.allFinite();
  }

 private:
  const MatrixX* R_;
  const VectorX* z_;
  int num_links_, num_extra_;
};

// sqrt(w) (phi(theta) - phi_prior) for one link.
struct PriorCost {
  PriorCost(const Vector10& prior, double scale) : prior_(prior), scale_(scale) {}
  template <typename T>
  bool operator()(const T* theta, T* residual) const {
    T phi[10];
    LogCholeskyToParameters(theta, phi);
    for (int k = 0; k < 10; ++k) residual[k] = T(scale_) * (phi[k] - T(prior_[k]));
    return true;
  }
  Vector10 prior_;
  double scale_;
};

}  // namespace

ConsistentResult SolveConsistent(const Eigen::Ref<const MatrixX>& W,
                                 const Eigen::Ref<const VectorX>& tau, int num_links,
                                 const Eigen::Ref<const VectorX>& phi_prior,
                                 const ConsistentOptions& options) {
  const int p = static_cast<int>(W.cols());
  const int num_extra = p - 10 * num_links;
  if (num_links < 1 || num_extra < 0 || phi_prior.size() != p || tau.size() != W.rows())
    throw Error("consistent estimation: sizes do not match (" + std::to_string(W.rows()) + " x " +
                std::to_string(p) + " regressor, " + std::to_string(tau.size()) +
                " measurements, " + std::to_string(phi_prior.size()) + " prior values, " +
                std::to_string(num_links) + " links)");
  if (!W.allFinite() || !tau.allFinite() || !phi_prior.allFinite())
    throw Error("consistent estimation: non-finite regressor, measurements or prior");

  // ||W phi - tau||^2 = ||R phi - z||^2 + const with [W tau] = Q [R z; 0 c].
  MatrixX R;
  VectorX z;
  {
    MatrixX A(W.rows(), p + 1);
    A.leftCols(p) = W;
    A.col(p) = tau;
    Eigen::HouseholderQR<Eigen::Ref<MatrixX>> qr(A);
    const int k = static_cast<int>(std::min<Eigen::Index>(W.rows(), p));
    R = MatrixX::Zero(k, p);
    R = qr.matrixQR().topLeftCorner(k, p).triangularView<Eigen::Upper>();
    z = qr.matrixQR().col(p).head(k);
  }

  if (options.start.size() != 0 && options.start.size() != p)
    throw Error("consistent estimation: the start has " + std::to_string(options.start.size()) +
                " values for " + std::to_string(p) + " parameters");
  const VectorX start_phi = options.start.size() != 0 ? options.start : VectorX(phi_prior);
  std::vector<Vector10> theta(num_links);
  for (int l = 0; l < num_links; ++l) {
    Vector10 start = start_phi.segment<10>(10 * l);
    if (!IsPhysicallyConsistent(start, 1e-9) && options.project_start) {
      // J = V diag(e) V^T with the eigenvalues e raised to a floor.
      const Eigen::SelfAdjointEigenSolver<Matrix4> eig(PseudoInertia(start));
      const double floor = std::max(1e-4 * eig.eigenvalues().maxCoeff(), 1e-6);
      const Eigen::Vector4d e = eig.eigenvalues().cwiseMax(floor);
      const Matrix4 J = eig.eigenvectors() * e.asDiagonal() * eig.eigenvectors().transpose();
      // Back from J: m = J33, h = J(0:3, 3), Io = tr(Sigma) E - Sigma.
      const Matrix3 S = J.topLeftCorner<3, 3>();
      const Matrix3 Io = S.trace() * Matrix3::Identity() - S;
      start << J(3, 3), J.topRightCorner<3, 1>(), Io(0, 0), Io(0, 1), Io(0, 2), Io(1, 1), Io(1, 2),
          Io(2, 2);
    }
    if (!IsPhysicallyConsistent(start, 1e-9)) {
      // A link that is not consistent starts as a body of `start_mass` at its frame origin with
      // the inertia of a 0.1 m sphere: near-zero masses would start where the gradient in the
      // log-Cholesky parameters vanishes (dphi/dalpha = 2 phi).
      start.setZero();
      start[0] = options.start_mass;
      start[4] = start[7] = start[9] = 0.004 * options.start_mass;
    }
    theta[l] = ParametersToLogCholesky(start);
  }
  VectorX extra = start_phi.tail(num_extra);

  ceres::Problem problem;
  std::vector<double*> blocks;
  for (int l = 0; l < num_links; ++l) blocks.push_back(theta[l].data());
  if (num_extra > 0) blocks.push_back(extra.data());
  problem.AddResidualBlock(new DataCost(&R, &z, num_links, num_extra), nullptr, blocks);
  const double scale = R.rows() > 0 ? R.colwise().squaredNorm().mean() : 1.0;
  for (int l = 0; l < num_links; ++l) {
    if (R.middleCols<10>(10 * l).norm() == 0.0) {
      problem.SetParameterBlockConstant(theta[l].data());
      continue;
    }
    if (options.prior_weight > 0.0)
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<PriorCost, 10, 10>(new PriorCost(
              phi_prior.segment<10>(10 * l), std::sqrt(options.prior_weight * scale))),
          nullptr, theta[l].data());
  }

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);

  ConsistentResult out;
  out.phi = VectorX(p);
  for (int l = 0; l < num_links; ++l)
    out.phi.segment<10>(10 * l) = LogCholeskyToParameters(theta[l]);
  out.phi.tail(num_extra) = extra;
  out.iterations = static_cast<int>(summary.iterations.size());
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  out.message = summary.BriefReport();
  return out;
}

}  // namespace motid
