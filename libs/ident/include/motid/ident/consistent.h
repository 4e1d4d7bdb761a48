// Physically consistent estimation of the standard parameters (docs/identification.md): every
// link's pseudo-inertia J = [[Sigma, h], [h^T, m]] (Sigma = tr(Io)/2 E - Io) is kept positive
// definite through the log-Cholesky parameters of Rucker & Wensing (RA-L 2022), so each link has
// a positive mass and an inertia that a mass distribution can have (the triangle inequalities of
// the principal moments about the centre of mass).
#pragma once

#include <string>

#include <Eigen/Core>

#include "motid/spatial/types.h"

namespace motid {

using Vector10 = Eigen::Matrix<double, 10, 1>;
using Matrix4 = Eigen::Matrix4d;

/// The 4x4 pseudo-inertia of 10 standard parameters [m, h, Ixx, Ixy, Ixz, Iyy, Iyz, Izz].
Matrix4 PseudoInertia(const Vector10& phi);

/// True if the pseudo-inertia is positive definite with its smallest eigenvalue above
/// `tolerance` times its largest.
bool IsPhysicallyConsistent(const Vector10& phi, double tolerance = 0.0);

/// Log-Cholesky parameters theta = [alpha, d1, d2, d3, s12, s23, s13, t1, t2, t3]:
/// J = U U^T with U = e^alpha [[e^d1, s12, s13, t1], [0, e^d2, s23, t2], [0, 0, e^d3, t3],
/// [0, 0, 0, 1]]. Every theta gives a physically consistent phi and every such phi has one theta.
/// Instantiated for double and ceres::Jet<double, 10>.
template <typename T>
void LogCholeskyToParameters(const T* theta, T* phi);
Vector10 LogCholeskyToParameters(const Vector10& theta);
/// The inverse map; throws motid::Error unless the pseudo-inertia is positive definite.
Vector10 ParametersToLogCholesky(const Vector10& phi);

struct ConsistentOptions {
  /// Weight of the prior term: the residuals sqrt(w s) (phi - phi_prior) of the inertial
  /// parameters join the data residuals, s the mean diagonal of W^T W. 0: no prior.
  double prior_weight = 0.0;
  int max_iterations = 200;
  /// Where the solver starts (size p); empty: the prior. A link whose start is not physically
  /// consistent (pseudo-inertia eigenvalues above 1e-9 times the largest) starts as a body of
  /// `start_mass` [kg] at its frame origin with the inertia of a 0.1 m sphere.
  VectorX start;
  double start_mass = 1.0;
  /// Instead, start such a link from the projection of its pseudo-inertia: eigenvalues raised to
  /// at least 1e-4 times the largest (and 1e-6); links still inconsistent use start_mass.
  bool project_start = false;
};

struct ConsistentResult {
  VectorX phi;  ///< standard parameters, every link physically consistent; joint terms free
  int iterations = 0;
  bool converged = false;
  double initial_cost = 0.0;  ///< 1/2 ||W phi - tau||^2 (plus the prior term) at the start
  double final_cost = 0.0;
  std::string message;  ///< the solver's summary line
};

/// Fits the standard parameters to W phi = tau (W: stacked regressor with the 10 num_links
/// inertial columns first, then the joint terms) with Ceres (Levenberg-Marquardt) over the
/// log-Cholesky parameters of each link, starting from options.start or `phi_prior`. Links whose
/// columns are all zero stay at the start value. Throws motid::Error on sizes that do not match or
/// non-finite input.
ConsistentResult SolveConsistent(const Eigen::Ref<const MatrixX>& W,
                                 const Eigen::Ref<const VectorX>& tau, int num_links,
                                 const Eigen::Ref<const VectorX>& phi_prior,
                                 const ConsistentOptions& options = {});

}  // namespace motid
