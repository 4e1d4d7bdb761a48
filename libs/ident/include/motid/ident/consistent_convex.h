// Physically consistent least squares as a convex problem: min 1/2 ||W phi - tau||^2 subject to
// every link's pseudo-inertia J(phi_l) being positive semi-definite (with a small floor), the
// linear-matrix-inequality form of Wensing, Kim & Slotine (RA-L 2017). Solved by ADMM
// (Boyd et al. 2011, Sec. 5): a linear solve with one prefactored matrix and a 4x4 eigenvalue
// clipping per link each iteration. Unlike the log-Cholesky fit (consistent.h), it converges when
// the optimum lies on the boundary of the consistent set, where log-Cholesky parameters diverge
// (docs/identification.md).
#pragma once

#include <string>

#include <Eigen/Core>

#include "motid/spatial/types.h"

namespace motid {

struct ConvexConsistentOptions {
  int max_iterations = 20000;
  /// Stops when the primal and dual residuals fall below abs_tolerance sqrt(p) plus
  /// rel_tolerance times the iterate's norm (scaled variables).
  double abs_tolerance = 1e-9;
  double rel_tolerance = 1e-7;
  /// Each pseudo-inertia's eigenvalues stay above this fraction of the largest eigenvalue of the
  /// start's (scaled) pseudo-inertia.
  double eigenvalue_floor = 1e-7;

  bool IsValid(std::string* error) const;
};

struct ConvexConsistentResult {
  VectorX phi;  ///< 10 per link, every pseudo-inertia positive definite
  int iterations = 0;
  bool converged = false;
  double primal_residual = 0.0, dual_residual = 0.0;
};

/// Solves min ||W phi - tau|| over physically consistent phi (10 num_links columns, nothing
/// else). W must have full column rank (add prior rows). `start` (10 num_links) is projected onto
/// the consistent set and used as the first iterate.
/// @throws motid::Error on sizes that do not match, non-finite input or a rank-deficient W.
ConvexConsistentResult SolveConsistentConvex(const Eigen::Ref<const MatrixX>& W,
                                             const Eigen::Ref<const VectorX>& tau, int num_links,
                                             const Eigen::Ref<const VectorX>& start,
                                             const ConvexConsistentOptions& options = {});

}  // namespace motid
