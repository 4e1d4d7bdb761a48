// The Gauss-Newton normal equations of a MotionProblem. Every cost of Eq. 1 is a sum of squared
// residuals (a target's weighted error, a bound's penalised violation), so with the rows
// dr/dx of each sample (x = (q, qd, qdd), by the CMTM Jacobians) the products J^T J and J^T r
// are formed per sample in x (3 nv) and mapped to the decision variables by the trajectory's
// sparse weights (Eq. 2), joint pair by joint pair: each joint's x depends on its own few
// coefficients only.
#include <algorithm>
#include <cmath>
#include <memory>

#include "motid/cmtm/jacobians.h"
#include "motid/motion/problem.h"
#include "problem_internal.h"

namespace motid {

namespace {

using internal::NeedsTrueAcceleration;

// A fixed partition of the samples (results independent of the thread count); few chunks, as each
// holds a num_variables-square matrix.
constexpr int kNormalChunks = 8;

}  // namespace

double MotionProblem::NormalEquationsChunk(const VectorX& z, int begin, int end, VectorX* gradient,
                                           MatrixX* hessian, internal::MotionWorkspace* w) const {
  const int nv = model_.nv(), n = model_.num_links(), nx = 3 * nv;
  const int npj = trajectory_->parameters_per_joint();
  const int np = trajectory_->num_parameters();
  const int nfa = static_cast<int>(options_.free_anchors.size());
  const MatrixX anchors = AnchorValues(z);
  MatrixX Hx(nx, nx), T(nv, nx);
  VectorX gx(nx), row(nx);
  // Link-motion Jacobians of the sample, computed when a term first needs them.
  std::vector<MatrixX> J_dyn(n), J_kin(n);
  std::vector<char> have_dyn(n), have_kin(n);
  const auto link_jacobian = [&](int link, bool kin) -> const MatrixX& {
    std::vector<MatrixX>& J = kin ? J_kin : J_dyn;
    std::vector<char>& have = kin ? have_kin : have_dyn;
    if (!have[link]) {
      J[link].resize(18, nx);
      GetLinkMotionJacobian(model_, kin ? w->kin : w->dyn, link, JacobianVariables::kCoordinates,
                            J[link]);
      have[link] = 1;
    }
    return J[link];
  };
  double total = 0.0;
  for (int k = begin; k < end; ++k) {
    const std::vector<int>& active = sample_terms_[k];
    if (active.empty()) continue;
    SampleCoordinates(z, anchors, k, w);
    if (needs_dynamics_)
      ComputeJacobianTerms(model_, w->q, w->qd, w->qdd, JacobianTermsKind::kDynamics, &w->dyn);
    if (needs_kinematics_)
      ComputeJacobianTerms(model_, w->q, w->qd, w->qdd, JacobianTermsKind::kKinematics, &w->kin);
    std::fill(have_dyn.begin(), have_dyn.end(), 0);
    std::fill(have_kin.begin(), have_kin.end(), 0);
    bool have_T = false;
    Hx.setZero();
    gx.setZero();
    bool any_row = false;
    for (const int t : active) {
      const Term& term = terms_[t];
      const double factor = term.time < 0.0 ? dt_[k] : 1.0;
      const bool kin = NeedsTrueAcceleration(term.quantity);
      const Data& d = kin ? w->kin : w->dyn;
      const int m = QuantitySize(term.quantity);
      Vector3 e_orient;
      const Eigen::Matrix<double, 6, 1> y = internal::TermQuantity(term, d, *w, &e_orient);
      for (int i = 0; i < m; ++i) {
        // r = sigma (y_i - reference), dr/dy_i = sigma.
        double sigma = 0.0, r = 0.0;
        if (term.kind == TermKind::kTarget) {
          sigma = std::sqrt(term.weight * factor);
          r = sigma * (term.quantity == Quantity::kLinkOrientation ? y[i] : y[i] - term.target[i]);
        } else {
          const double hi = y[i] - (term.upper[i] - options_.penalty_margin);
          const double lo = (term.lower[i] + options_.penalty_margin) - y[i];
          sigma = std::sqrt(options_.penalty_weight * term.weight * factor);
          if (hi > 0.0)
            r = sigma * hi;
          else if (lo > 0.0)
            r = -sigma * lo;
          else
            continue;
        }
        total += r * r;
        if (sigma == 0.0) continue;
        // The row sigma dy_i/dx, by the chain of the gradient with dc/dy = sigma e_i.
        Eigen::Matrix<double, 6, 1> gy = Eigen::Matrix<double, 6, 1>::Zero();
        gy[i] = sigma;
        w->g_x.setZero();
        auto& wl = kin ? w->w_kin : w->w_dyn;
        const int la = term.point.link, lb = term.other.link;
        if (la >= 0) wl[la].setZero();
        if (lb >= 0) wl[lb].setZero();
        const bool tau = internal::ChainTermGradient(model_, term, d, gy, e_orient, w);
        row = w->g_x;
        if (tau) {
          if (!have_T) {
            GetTorqueJacobian(model_, &w->dyn, JacobianVariables::kCoordinates, T);
            have_T = true;
          }
          row.noalias() += T.row(term.coordinate).transpose() * sigma;
          w->g_tau.setZero();
        }
        for (const int l : {la, lb}) {
          if (l < 0 || wl[l].isZero(0.0)) continue;
          row.noalias() += link_jacobian(l, kin).transpose() * wl[l];
          wl[l].setZero();
        }
        Hx.selfadjointView<Eigen::Lower>().rankUpdate(row);
        gx.noalias() += r * row;
        any_row = true;
      }
    }
    if (!any_row) continue;
    // Map to the decision variables: joint j's x entries (q_j, qd_j, qdd_j) = B_j a_j with its
    // coefficients [first, first + width) and its free anchor values.
    const SampleWeights& sw = weights_[k];
    const int width = static_cast<int>(sw.weights.rows());
    const int mj = width + nfa;
    Eigen::Matrix<double, Eigen::Dynamic, 3> Bt(mj, 3);  // B_j^T, the same for every joint
    Bt.topRows(width) = sw.weights;
    for (int f = 0; f < nfa; ++f) Bt.row(width + f) = sw.anchors.row(options_.free_anchors[f]);
    const auto index = [&](int j, int v) {
      return v < width ? j * npj + sw.first + v : np + (v - width) * nv + j;
    };
    const MatrixX H = Hx.selfadjointView<Eigen::Lower>();
    Eigen::Matrix3d Hjl;
    MatrixX block(mj, mj);
    for (int j = 0; j < nv; ++j) {
      const Eigen::Vector3d gj(gx[j], gx[nv + j], gx[2 * nv + j]);
      const VectorX gb = Bt * gj;
      for (int v = 0; v < mj; ++v) (*gradient)[index(j, v)] += 2.0 * gb[v];
      for (int l = 0; l <= j; ++l) {
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) Hjl(a, b) = H(a * nv + j, b * nv + l);
        block.noalias() = Bt * Hjl * Bt.transpose();
        for (int u = 0; u < mj; ++u)
          for (int v = 0; v < mj; ++v) {
            const int r = index(j, u), c = index(l, v);
            (*hessian)(r, c) += 2.0 * block(u, v);
            if (l != j) (*hessian)(c, r) += 2.0 * block(u, v);
          }
      }
    }
  }
  return total;
}

double MotionProblem::EvaluateNormalEquations(const VectorX& z, VectorX* gradient,
                                              MatrixX* hessian) const {
  assert(z.size() == num_variables());
  const int K = static_cast<int>(times_.size());
  const int nz = num_variables();
  const int chunks = std::min(kNormalChunks, K);
  std::vector<double> values(chunks, 0.0);
  std::vector<VectorX> grads(chunks);
  std::vector<MatrixX> hessians(chunks);
  auto body = [&](int c) {
    internal::MotionWorkspace ws(model_);
    const int begin = static_cast<int>(static_cast<long>(K) * c / chunks);
    const int end = static_cast<int>(static_cast<long>(K) * (c + 1) / chunks);
    grads[c] = VectorX::Zero(nz);
    hessians[c] = MatrixX::Zero(nz, nz);
    values[c] = NormalEquationsChunk(z, begin, end, &grads[c], &hessians[c], &ws);
  };
  internal::RunChunks(options_.num_threads, chunks, body);
  double total = 0.0;
  gradient->setZero(nz);
  hessian->setZero(nz, nz);
  for (int c = 0; c < chunks; ++c) {  // fixed order: deterministic
    total += values[c];
    *gradient += grads[c];
    *hessian += hessians[c];
  }
  return total;
}

}  // namespace motid
