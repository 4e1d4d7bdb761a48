// Body-segment inertial parameters of a human (or any floating-base) model from its base-link
// dynamics (Ayusawa, Venture & Nakamura, IJRR 2014): the six equations of the unactuated root,
// Y_root(q, qd, qdd) phi = (J^T w)_root, hold with no joint torque at all, so the motion (markers
// through inverse kinematics) and the force plates (the external wrenches w) identify the
// segments' masses, centres of mass and inertias as far as the root rows determine them.
//
// What the root rows cannot determine is decided by a prior (the scaled model): a point mass at a
// joint centre can move between the two segments the joint connects without changing any root
// wrench, so single segment masses are never identifiable from these rows, while the total mass
// and the whole-body centre of mass are (docs/identification.md, "Segment parameters").
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "motid/cmtm/external_wrenches.h"
#include "motid/ident/base_parameters.h"
#include "motid/model/model.h"

namespace motid {

/// One frame of a trial: coordinates, their derivatives (nv each) and the external loads.
struct SegmentFrame {
  VectorX q, qd, qdd;
  std::vector<ExternalWrench> loads;
};

struct SegmentIdentificationOptions {
  /// [kg] the measured body mass; > 0 adds sum(m) = body_mass as a weighted equation.
  double body_mass = 0.0;
  /// Weight of the body-mass equation, relative to the RMS column norm of the stacked root rows.
  double body_mass_weight = 1.0;
  /// Weight w of the prior: residuals sqrt(w) n_c (phi_c - prior_c) with n_c the norm of column c
  /// of the stacked root rows (at least 1e-3 of their RMS), so each parameter is held relative to
  /// what the data say about it. > 0: the null space of the root rows is decided by the prior.
  double prior_weight = 1e-3;
  /// Pairs of link names (left, right) whose parameters are tied as mirror images about the
  /// plane normal to `mirror_axis` of their frames (OpenSim's models: 2, the lateral z axis).
  std::vector<std::pair<std::string, std::string>> symmetric_pairs;
  int mirror_axis = 2;
  /// Weight of the symmetry equations, relative like body_mass_weight.
  double symmetry_weight = 1.0;
  /// Iterations of the physically consistent fit (SolveConsistentConvex; with no prior, the
  /// log-Cholesky SolveConsistent) when the linear estimate has a link that is not consistent.
  int max_iterations = 20000;

  /// False, with the reason in `error` (if not null), for a value out of range.
  bool IsValid(std::string* error) const;
};

struct SegmentIdentificationResult {
  VectorX phi;                    ///< 10 per link, every link physically consistent
  BaseParameters base;            ///< of the stacked root rows
  VectorX base_estimate;          ///< least-squares base parameters (data only)
  VectorX base_sigma_percent;     ///< their relative standard deviations [%]
  double condition_number = 0.0;  ///< of the base regressor
  /// Per standard parameter (10 per link): the relative standard deviation [%] that the data
  /// alone give it (from the base covariance); infinite where it is not identifiable.
  VectorX sigma_percent;
  /// Per standard parameter: whether the root rows determine it on its own (its unit vector is
  /// in the row space of the stacked rows). The others are known only in combinations.
  std::vector<bool> identifiable;
  std::vector<std::string> unidentifiable;  ///< their names
  /// RMS of the root equations' residual [N, N m] with the prior and with the estimate.
  double residual_rms_prior = 0.0, residual_rms_estimate = 0.0;
  /// True when the linear prior-regularised estimate was already physically consistent (it is
  /// then the optimum) or the consistent fit converged.
  bool converged = false;
  bool used_consistent_fit = false;  ///< the constrained fit ran
  int iterations = 0;
};

/// Masses (10 per link vector -> num_links): phi[10 i].
VectorX SegmentMasses(const VectorX& phi);
/// Centres of mass [m] in the link frames, h / m (zero for a massless link); num_links x 3.
Eigen::MatrixX3d SegmentCentresOfMass(const VectorX& phi);

/// The six root rows of the regressor (10 per link; no joint terms) and their right-hand side
/// (J^T w)_root for one frame, in the root link frame: Y phi = b for the true parameters. The
/// root joint must have 6 coordinates (free, or a coupled joint such as OpenSim's pelvis).
/// @throws motid::Error otherwise, or on sizes that do not match the model.
void RootEquations(const Model& model, const SegmentFrame& frame, Eigen::Ref<MatrixX> Y,
                   Eigen::Ref<VectorX> b);

/// The root rows stacked over frames (6 per frame, frame-major) and their right-hand sides.
/// Frames of several trials are simply concatenated.
void StackRootEquations(const Model& model, const std::vector<SegmentFrame>& frames, MatrixX* W,
                        VectorX* b);

/// True if the linear function d^T phi of the standard parameters is determined by the rows that
/// gave `base` (d lies in their row space); then d^T phi = c^T beta with `c` (may be null).
bool IsIdentifiableCombination(const BaseParameters& base, const Eigen::Ref<const VectorX>& d,
                               VectorX* c = nullptr);

/// The 10 x 10 map of a link's parameters to those of its mirror image about the plane normal
/// to `axis` of the link frame (m and the in-plane first moments stay; the first moment along the
/// axis and the products of inertia with it change sign).
Eigen::Matrix<double, 10, 10> MirrorParameterMap(int axis);

/// `phi` (10 per link) with every link's log-Cholesky parameters (consistent.h) plus Gaussian
/// noise of standard deviation `sigma` from `seed`: a physically consistent stand-in for a scaled
/// generic model in studies of identification. @throws motid::Error if a link is not consistent.
VectorX PerturbedParameters(const VectorX& phi, double sigma, unsigned seed);

/// Identifies the segment parameters from `frames` (one or several trials) with `phi_prior`
/// (10 per link): the least-squares fit of the root equations, the prior, the body mass and the
/// symmetry equations; physically consistent by a log-Cholesky fit (SolveConsistent) when the
/// linear optimum is not.
/// @throws motid::Error on bad options, sizes, unknown link names or non-finite data.
SegmentIdentificationResult IdentifySegmentParameters(const Model& model,
                                                      const std::vector<SegmentFrame>& frames,
                                                      const VectorX& phi_prior,
                                                      const SegmentIdentificationOptions& options);

}  // namespace motid
