#include "motid/ident/segment_identification.h"

#include <cassert>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/QR>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/core/error.h"
#include "motid/ident/consistent.h"
#include "motid/ident/consistent_convex.h"
#include "motid/ident/estimation.h"
#include "motid/ident/regressor.h"

namespace motid {

bool SegmentIdentificationOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (!(body_mass >= 0.0) || !std::isfinite(body_mass)) return fail("body_mass must be >= 0 [kg]");
  if (!(body_mass_weight > 0.0) || !std::isfinite(body_mass_weight))
    return fail("body_mass_weight must be positive");
  if (!(prior_weight >= 0.0) || !std::isfinite(prior_weight))
    return fail("prior_weight must be >= 0");
  if (mirror_axis < 0 || mirror_axis > 2) return fail("mirror_axis must be 0, 1 or 2");
  if (!(symmetry_weight > 0.0) || !std::isfinite(symmetry_weight))
    return fail("symmetry_weight must be positive");
  if (max_iterations < 1) return fail("max_iterations must be at least 1");
  return true;
}

VectorX SegmentMasses(const VectorX& phi) {
  const int L = static_cast<int>(phi.size()) / kParametersPerLink;
  VectorX m(L);
  for (int i = 0; i < L; ++i) m[i] = phi[kParametersPerLink * i];
  return m;
}

Eigen::MatrixX3d SegmentCentresOfMass(const VectorX& phi) {
  const int L = static_cast<int>(phi.size()) / kParametersPerLink;
  Eigen::MatrixX3d c = Eigen::MatrixX3d::Zero(L, 3);
  for (int i = 0; i < L; ++i) {
    const double m = phi[kParametersPerLink * i];
    if (m > 0.0) c.row(i) = phi.segment<3>(kParametersPerLink * i + 1).transpose() / m;
  }
  return c;
}

Eigen::Matrix<double, 10, 10> MirrorParameterMap(int axis) {
  assert(axis >= 0 && axis <= 2);
  Eigen::Matrix<double, 10, 1> s = Eigen::Matrix<double, 10, 1>::Ones();
  s[1 + axis] = -1.0;
  // Products of inertia in [m, mcx, mcy, mcz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]: Ixy (5), Ixz (6),
  // Iyz (8); each changes sign when it involves the mirrored axis.
  const int products[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  const int index[3] = {5, 6, 8};
  for (int k = 0; k < 3; ++k)
    if (products[k][0] == axis || products[k][1] == axis) s[index[k]] = -1.0;
  return s.asDiagonal();
}

VectorX PerturbedParameters(const VectorX& phi, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, sigma);
  VectorX out = phi;
  for (int i = 0; i < static_cast<int>(phi.size()) / kParametersPerLink; ++i) {
    Vector10 theta = ParametersToLogCholesky(phi.segment<10>(kParametersPerLink * i));
    for (int k = 0; k < 10; ++k) theta[k] += n(rng);
    out.segment<10>(kParametersPerLink * i) = LogCholeskyToParameters(theta);
  }
  return out;
}

void RootEquations(const Model& model, const SegmentFrame& frame, Eigen::Ref<MatrixX> Y,
                   Eigen::Ref<VectorX> b) {
  if (model.num_links() == 0 || model.link(0).nv != 6)
    throw Error(std::string("segment identification: the root joint of '")
                    .append(model.name())
                    .append("' must have 6 coordinates (a free or 6-coordinate coupled joint)"));
  if (frame.q.size() != model.nv() || frame.qd.size() != model.nv() ||
      frame.qdd.size() != model.nv())
    throw Error("segment identification: a frame's q, qd, qdd do not have the model's " +
                std::to_string(model.nv()) + " coordinates");
  if (Y.rows() != 6 || Y.cols() != kParametersPerLink * model.num_links() || b.size() != 6)
    throw Error("segment identification: RootEquations needs a 6 x 10 num_links block");
  RegressorData rd(model, RegressorOptions{});
  Y = ComputeRegressor(model, frame.q, frame.qd, frame.qdd, &rd).topRows(6);
  // (J^T w)_root: the loads' share of the root wrench, whatever the inertias.
  Data d(model);
  const Vector6 free =
      ComputeInverseDynamics(model, frame.q, frame.qd, frame.qdd, {}, &d).head<6>();
  b = free - ComputeInverseDynamics(model, frame.q, frame.qd, frame.qdd, frame.loads, &d).head<6>();
}

void StackRootEquations(const Model& model, const std::vector<SegmentFrame>& frames, MatrixX* W,
                        VectorX* b) {
  const int F = static_cast<int>(frames.size());
  W->resize(6 * F, kParametersPerLink * model.num_links());
  b->resize(6 * F);
  for (int f = 0; f < F; ++f) {
    const SegmentFrame& fr = frames[static_cast<std::size_t>(f)];
    if (!fr.q.allFinite() || !fr.qd.allFinite() || !fr.qdd.allFinite())
      throw Error("segment identification: frame " + std::to_string(f) + " is not finite");
    RootEquations(model, fr, W->middleRows(6 * f, 6), b->segment(6 * f, 6));
  }
  if (!b->allFinite()) throw Error("segment identification: a load of the frames is not finite");
}

bool IsIdentifiableCombination(const BaseParameters& base, const Eigen::Ref<const VectorX>& d,
                               VectorX* c) {
  // K(:, independent) = I, so d = K^T c forces c = d(independent); d is identifiable iff that c
  // reproduces d.
  VectorX cc(base.rank());
  for (int k = 0; k < base.rank(); ++k) cc[k] = d[base.independent[static_cast<std::size_t>(k)]];
  const bool ok = (base.K.transpose() * cc - d).norm() <= 1e-8 * (1.0 + d.norm());
  if (c) *c = cc;
  return ok;
}

SegmentIdentificationResult IdentifySegmentParameters(const Model& model,
                                                      const std::vector<SegmentFrame>& frames,
                                                      const VectorX& phi_prior,
                                                      const SegmentIdentificationOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw Error("segment identification: " + why);
  const int L = model.num_links(), p = kParametersPerLink * L;
  if (phi_prior.size() != p || !phi_prior.allFinite())
    throw Error("segment identification: the prior has " + std::to_string(phi_prior.size()) +
                " finite parameters, the model needs " + std::to_string(p));
  if (frames.size() < 2) throw Error("segment identification: at least 2 frames are needed");
  std::vector<std::pair<int, int>> pairs;
  for (const auto& [left, right] : options.symmetric_pairs) {
    const int a = model.FindLink(left), c = model.FindLink(right);
    if (a < 0 || c < 0 || a == c)
      throw Error(std::string("segment identification: symmetric pair '")
                      .append(left)
                      .append("', '")
                      .append(right)
                      .append("' does not name two links of the model"));
    pairs.emplace_back(a, c);
  }
  MatrixX W;
  VectorX b;
  StackRootEquations(model, frames, &W, &b);

  SegmentIdentificationResult r;
  const std::vector<std::string> names = RegressorColumnNames(model, RegressorOptions{});
  // Combinations the frames excite too weakly for a least-squares estimate (condition number
  // above 1e9) count as unidentifiable: the pivot tolerance grows until the base regressor is
  // well enough conditioned.
  BaseParameterOptions bo;
  for (;; bo.tolerance *= 10.0) {
    r.base = ComputeBaseParameters(W, names, PreferredPivotOrder(model, RegressorOptions{}), bo);
    if (bo.tolerance >= 1e-3 || ConditionNumber(r.base.BaseRegressor(W)) < 1e9) break;
  }
  const LeastSquaresResult ls = SolveLeastSquares(r.base.BaseRegressor(W), b, 6);
  r.base_estimate = ls.beta;
  r.base_sigma_percent = ls.relative_std_percent;
  r.condition_number = ls.condition_number;
  r.sigma_percent = VectorX::Constant(p, std::numeric_limits<double>::infinity());
  r.identifiable.assign(static_cast<std::size_t>(p), false);
  for (int c = 0; c < p; ++c) {
    VectorX coeff;
    if (!IsIdentifiableCombination(r.base, VectorX::Unit(p, c), &coeff)) {
      r.unidentifiable.push_back(names[static_cast<std::size_t>(c)]);
      continue;
    }
    r.identifiable[static_cast<std::size_t>(c)] = true;
    const double value = coeff.dot(ls.beta);
    const double sd = std::sqrt(std::max(0.0, coeff.dot(ls.covariance * coeff)));
    r.sigma_percent[c] =
        value != 0.0 ? 100.0 * sd / std::abs(value) : std::numeric_limits<double>::infinity();
  }

  // The augmented system: the frames, the body mass and the symmetry equations.
  const double column_rms = std::sqrt(W.colwise().squaredNorm().mean()) + 1e-12;
  const int extra = (options.body_mass > 0.0 ? 1 : 0) + 10 * static_cast<int>(pairs.size());
  MatrixX Wa = MatrixX::Zero(W.rows() + extra, p);
  VectorX ba = VectorX::Zero(W.rows() + extra);
  Wa.topRows(W.rows()) = W;
  ba.head(W.rows()) = b;
  int row = static_cast<int>(W.rows());
  if (options.body_mass > 0.0) {
    const double w = options.body_mass_weight * column_rms;
    for (int i = 0; i < L; ++i) Wa(row, kParametersPerLink * i) = w;
    ba[row++] = w * options.body_mass;
  }
  const Eigen::Matrix<double, 10, 10> M = MirrorParameterMap(options.mirror_axis);
  for (const auto& [a, c] : pairs) {
    const double w = options.symmetry_weight * column_rms;
    Wa.block(row, kParametersPerLink * a, 10, 10) = w * Eigen::Matrix<double, 10, 10>::Identity();
    Wa.block(row, kParametersPerLink * c, 10, 10) = -w * M;
    row += 10;
  }

  // The prior as equations sqrt(w) n_c (phi_c - prior_c), n_c the norm of column c of the root
  // rows (at least 1e-3 of their RMS): every parameter is held with the same weight relative to
  // what the data say about it, whatever its unit.
  const int np = options.prior_weight > 0.0 ? p : 0;
  MatrixX Wp = MatrixX::Zero(Wa.rows() + np, p);
  VectorX bp = VectorX::Zero(Wa.rows() + np);
  Wp.topRows(Wa.rows()) = Wa;
  bp.head(Wa.rows()) = ba;
  for (int c = 0; c < np; ++c) {
    const double w = std::sqrt(options.prior_weight) * std::max(W.col(c).norm(), 1e-3 * column_rms);
    Wp(Wa.rows() + c, c) = w;
    bp[Wa.rows() + c] = w * phi_prior[c];
  }
  // The linear optimum; when every link of it is physically consistent it is also the consistent
  // optimum. Without a prior the system is singular and the null space stays at the prior.
  VectorX phi = np > 0 ? VectorX(Wp.colPivHouseholderQr().solve(bp))
                       : r.base.ToStandard(r.base_estimate, phi_prior);
  if (!phi.allFinite()) throw Error("segment identification: the estimate is not finite");
  bool consistent = true;
  for (int i = 0; i < L; ++i)
    consistent =
        consistent && IsPhysicallyConsistent(phi.segment<10>(kParametersPerLink * i), 1e-9);
  if (consistent) {
    r.phi = phi;
    r.converged = true;
  } else if (np > 0) {
    // The convex form converges where the optimum touches the boundary of the consistent set
    // (a link whose data-determined combinations conflict with the prior).
    ConvexConsistentOptions co;
    co.max_iterations = options.max_iterations;
    const ConvexConsistentResult fit = SolveConsistentConvex(Wp, bp, L, phi, co);
    r.phi = fit.phi;
    r.converged = fit.converged;
    r.iterations = fit.iterations;
    r.used_consistent_fit = true;
  } else {
    ConsistentOptions co;
    co.max_iterations = options.max_iterations;
    co.start = phi;
    co.project_start = true;
    const ConsistentResult fit = SolveConsistent(Wp, bp, L, phi_prior, co);
    r.phi = fit.phi;
    r.converged = fit.converged;
    r.iterations = fit.iterations;
    r.used_consistent_fit = true;
  }
  const double rows = static_cast<double>(W.rows());
  r.residual_rms_prior = std::sqrt((W * phi_prior - b).squaredNorm() / rows);
  r.residual_rms_estimate = std::sqrt((W * r.phi - b).squaredNorm() / rows);
  return r;
}

}  // namespace motid
