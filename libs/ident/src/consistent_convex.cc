#include "motid/ident/consistent_convex.h"

#include <cmath>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "motid/core/error.h"
#include "motid/ident/consistent.h"

namespace motid {
namespace {

using Matrix10 = Eigen::Matrix<double, 10, 10>;
constexpr double kSqrt2 = 1.4142135623730951;
constexpr int kPairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// A symmetric 4x4 as 10 coordinates in which the Euclidean norm is the Frobenius norm.
Vector10 Vecs(const Matrix4& J) {
  Vector10 y;
  for (int k = 0; k < 4; ++k) y[k] = J(k, k);
  for (int k = 0; k < 6; ++k) y[4 + k] = kSqrt2 * J(kPairs[k][0], kPairs[k][1]);
  return y;
}

Matrix4 Unvecs(const Vector10& y) {
  Matrix4 J;
  for (int k = 0; k < 4; ++k) J(k, k) = y[k];
  for (int k = 0; k < 6; ++k)
    J(kPairs[k][0], kPairs[k][1]) = J(kPairs[k][1], kPairs[k][0]) = y[4 + k] / kSqrt2;
  return J;
}

// The Frobenius projection onto {J : eig(J) >= floor}.
Vector10 Project(const Vector10& y, double floor) {
  const Eigen::SelfAdjointEigenSolver<Matrix4> eig(Unvecs(y));
  const Eigen::Vector4d e = eig.eigenvalues().cwiseMax(floor);
  return Vecs(eig.eigenvectors() * e.asDiagonal() * eig.eigenvectors().transpose());
}

}  // namespace

bool ConvexConsistentOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (max_iterations < 1) return fail("max_iterations must be at least 1");
  if (!(abs_tolerance > 0.0) || !(rel_tolerance > 0.0) || !std::isfinite(abs_tolerance) ||
      !std::isfinite(rel_tolerance))
    return fail("the tolerances must be positive");
  if (!(eigenvalue_floor > 0.0) || !(eigenvalue_floor < 1.0))
    return fail("eigenvalue_floor must be in (0, 1)");
  return true;
}

ConvexConsistentResult SolveConsistentConvex(const Eigen::Ref<const MatrixX>& W,
                                             const Eigen::Ref<const VectorX>& tau, int num_links,
                                             const Eigen::Ref<const VectorX>& start,
                                             const ConvexConsistentOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw Error("convex consistent estimation: " + why);
  const int p = 10 * num_links;
  if (num_links < 1 || W.cols() != p || tau.size() != W.rows() || start.size() != p)
    throw Error("convex consistent estimation: sizes do not match (" + std::to_string(W.rows()) +
                " x " + std::to_string(W.cols()) + " regressor, " + std::to_string(tau.size()) +
                " measurements, " + std::to_string(start.size()) + " start values, " +
                std::to_string(num_links) + " links)");
  if (!W.allFinite() || !tau.allFinite() || !start.allFinite())
    throw Error("convex consistent estimation: non-finite regressor, measurements or start");

  // Scaled variables y_l = vecs(S_l J(phi_l) S_l), S_l = diag(a, a, a, b): a congruence keeps
  // the constraint a PSD cone (the projection stays an eigenvalue clipping) while bringing the
  // mass and the inertia entries of the Hessian near 1.
  const MatrixX Hphi = W.transpose() * W;
  std::vector<Matrix10> T(static_cast<std::size_t>(num_links)),
      Tinv(static_cast<std::size_t>(num_links));
  const double tiny = 1e-12 * (Hphi.diagonal().maxCoeff() + 1e-300);
  for (int l = 0; l < num_links; ++l) {
    const double Hm = std::max(Hphi(10 * l, 10 * l), tiny);
    const double HI = std::max((Hphi(10 * l + 4, 10 * l + 4) + Hphi(10 * l + 7, 10 * l + 7) +
                                Hphi(10 * l + 9, 10 * l + 9)) /
                                   3.0,
                               tiny);
    const Eigen::Vector4d s(std::pow(HI, 0.25), std::pow(HI, 0.25), std::pow(HI, 0.25),
                            std::pow(Hm, 0.25));
    Matrix10& Tl = T[static_cast<std::size_t>(l)];
    for (int k = 0; k < 10; ++k)
      Tl.col(k) = Vecs(s.asDiagonal() * PseudoInertia(Vector10::Unit(k)) * s.asDiagonal());
    Tinv[static_cast<std::size_t>(l)] = Tl.inverse();
  }
  MatrixX Ay(W.rows(), p);
  for (int l = 0; l < num_links; ++l)
    Ay.middleCols<10>(10 * l) = W.middleCols<10>(10 * l) * Tinv[static_cast<std::size_t>(l)];
  const MatrixX H = Ay.transpose() * Ay;
  const VectorX g = Ay.transpose() * tau;

  VectorX z(p), floor(num_links);
  for (int l = 0; l < num_links; ++l) {
    const Vector10 y = T[static_cast<std::size_t>(l)] * start.segment<10>(10 * l);
    const double top = Eigen::SelfAdjointEigenSolver<Matrix4>(Unvecs(y)).eigenvalues().maxCoeff();
    floor[l] = options.eigenvalue_floor * std::max(top, 1e-12);
    z.segment<10>(10 * l) = Project(y, floor[l]);
  }
  VectorX u = VectorX::Zero(p), x(p), rhs(p), z_old(p);
  double rho = H.trace() / p;
  auto factor = [&](double r) {
    MatrixX M = H;
    M.diagonal().array() += r;
    return Eigen::LLT<MatrixX>(M);
  };
  Eigen::LLT<MatrixX> llt = factor(rho);
  if (llt.info() != Eigen::Success)
    throw Error("convex consistent estimation: the regressor is not positive definite");

  ConvexConsistentResult out;
  const double sqrt_p = std::sqrt(static_cast<double>(p));
  for (int k = 1; k <= options.max_iterations; ++k) {
    rhs = g + rho * (z - u);
    x = llt.solve(rhs);
    z_old = z;
    for (int l = 0; l < num_links; ++l)
      z.segment<10>(10 * l) = Project(x.segment<10>(10 * l) + u.segment<10>(10 * l), floor[l]);
    u += x - z;
    out.primal_residual = (x - z).norm();
    out.dual_residual = rho * (z - z_old).norm();
    out.iterations = k;
    const double eps_primal =
        options.abs_tolerance * sqrt_p + options.rel_tolerance * std::max(x.norm(), z.norm());
    const double eps_dual = options.abs_tolerance * sqrt_p + options.rel_tolerance * rho * u.norm();
    if (out.primal_residual <= eps_primal && out.dual_residual <= eps_dual) {
      out.converged = true;
      break;
    }
    // Residual balancing (Boyd et al. 2011, Sec. 3.4.1); u is the scaled dual, so it rescales.
    if (k % 20 == 0 && (out.primal_residual > 10.0 * out.dual_residual ||
                        out.dual_residual > 10.0 * out.primal_residual)) {
      const double f = out.primal_residual > out.dual_residual ? 2.0 : 0.5;
      rho *= f;
      u /= f;
      llt = factor(rho);
    }
  }
  out.phi.resize(p);
  for (int l = 0; l < num_links; ++l)
    out.phi.segment<10>(10 * l) = Tinv[static_cast<std::size_t>(l)] * z.segment<10>(10 * l);
  return out;
}

}  // namespace motid
