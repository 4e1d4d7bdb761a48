// Link-motion, link-force, joint-force and torque Jacobians from the prepared world-frame terms
// (see jacobian_terms.cc for the correspondence with the paper's Appendix-B blocks).
#include "motid/cmtm/jacobians.h"

#include <cassert>

#include "coupled_pass.h"
#include "motid/spatial/motion.h"
#include "torque_columns.h"

namespace motid {

namespace {

// Columns of coordinate c for row link j in the world frame: the three 18-vectors
// [dalpha; dv; dvdot] of its theta, psi and psidot columns (ancestor or self k of j).
struct WorldColumns {
  Vector6 s, t, u, y;
};

inline WorldColumns Columns(const Data& d, int c) {
  return {d.SY.col(c).head<6>(), d.TU.col(c).head<6>(), d.TU.col(c).tail<6>(),
          d.SY.col(c).tail<6>()};
}

// Columns of one n-DOF joint in one row: row <- row Q for the block lower-triangular Q of
// ComputeCoordinateMap, with fixed-size n x n blocks.
template <int n, typename Row>
void MapRow(const CoordinateMap& Q, int nv, int iv, Row&& row) {
  using RowN = Eigen::Matrix<double, 1, n>;
  const RowN r0 = row.template segment<n>(iv), r1 = row.template segment<n>(nv + iv),
             r2 = row.template segment<n>(2 * nv + iv);
  if (r0.isZero(0.0) && r1.isZero(0.0) && r2.isZero(0.0)) return;
  const auto Qb = [&](int a, int b) { return Q.template block<n, n>(a * n, b * n); };
  row.template segment<n>(iv) = r0 * Qb(0, 0) + r1 * Qb(1, 0) + r2 * Qb(2, 0);
  row.template segment<n>(nv + iv) = r1 * Qb(1, 1) + r2 * Qb(2, 1);
  row.template segment<n>(2 * nv + iv) = r2 * Qb(2, 2);
}

// J <- J blockdiag(Q) in the [theta | psi | psidot] layout (no allocation).
void ApplyCoordinateMaps(const Model& model, const Data& d, Eigen::Ref<MatrixX> J) {
  const int nv = model.nv();
  for (const int k : d.mapped_links) {
    const JointType type = model.joint_type(k);
    const int iv = model.link(k).idx_v;
    if (type == JointType::kSpherical) {
      for (int r = 0; r < J.rows(); ++r) MapRow<3>(d.Q[k], nv, iv, J.row(r));
    } else if (type == JointType::kFree) {
      for (int r = 0; r < J.rows(); ++r) MapRow<6>(d.Q[k], nv, iv, J.row(r));
    }
  }
}

// The columns of one spherical joint, [c0 c1 c2] <- [c0 c1 c2] Q (torque_columns.h).
void MapSphericalColumns(const CoordinateMap& Q, int nv, int iv, Eigen::Ref<MatrixX> J) {
  double m[36];
  Eigen::Map<Matrix3>{m} = Q.block<3, 3>(0, 0);
  Eigen::Map<Matrix3>{m + 9} = Q.block<3, 3>(3, 0);
  Eigen::Map<Matrix3>{m + 18} = Q.block<3, 3>(6, 0);
  Eigen::Map<Matrix3>{m + 27} = Q.block<3, 3>(6, 3);
  internal::TorqueColumnKernelsFor(internal::SelectedIsa())
      .spherical_map(m, J.rows(), J.outerStride(), J.col(iv).data(), J.col(nv + iv).data(),
                     J.col(2 * nv + iv).data());
}

// The terms of coordinate column g (0..2) of a spherical joint at iv: the tangent columns of the
// joint combined by column g of Q = [Jr 0 0; W Jr 0; W2 W1 Jr] (3x3 blocks). With S, Y, T, U and
// the force columns F0, F1, F2 of the tangent columns k:
//   tu = sum_k [T; U]_k Jr_kg + [S; Y]_k W_kg + [0; S]_k W2_kg,  sy = sum_k [S; Y]_k Jr_kg +
//   [0; S]_k W1_kg,  f = sum_k (F0 Jr + F1 W + F2 W2, F1 Jr + F2 W1, F2 Jr)_kg.
void MapSphericalColumnTerms(const CoordinateMap& Q, const Data& d, int nv, int iv, int g,
                             double* tu, double* sy, double* f) {
  double jr[3], w[3], w2[3], w1[3];
  const double *TU[3], *SY[3], *F0[3], *F1[3], *F2[3];
  for (int k = 0; k < 3; ++k) {
    const int c = iv + k;
    jr[k] = Q(k, g), w[k] = Q(3 + k, g), w2[k] = Q(6 + k, g), w1[k] = Q(6 + k, 3 + g);
    TU[k] = d.TU.data() + 12 * c;
    SY[k] = d.SY.data() + 12 * c;
    F0[k] = d.F.data() + 6 * c;
    F1[k] = d.F.data() + 6 * (nv + c);
    F2[k] = d.F.data() + 6 * (2 * nv + c);
  }
  // Each output once, as a short sum over the three tangent columns (no long-lived sums).
  for (int l = 0; l < 12; ++l) {
    double x = 0.0, y = 0.0;
    for (int k = 0; k < 3; ++k) {
      x += jr[k] * TU[k][l] + w[k] * SY[k][l];
      y += jr[k] * SY[k][l];
      if (l >= 6) x += w2[k] * SY[k][l - 6], y += w1[k] * SY[k][l - 6];
    }
    tu[l] = x;
    sy[l] = y;
  }
  for (int l = 0; l < 6; ++l) {
    double x = 0.0, y = 0.0, z = 0.0;
    for (int k = 0; k < 3; ++k) {
      x += jr[k] * F0[k][l] + w[k] * F1[k][l] + w2[k] * F2[k][l];
      y += jr[k] * F1[k][l] + w1[k] * F2[k][l];
      z += jr[k] * F2[k][l];
    }
    f[l] = x;
    f[6 + l] = y;
    f[12 + l] = z;
  }
}

// The same for the nv rows of the full torque Jacobian. Q is block lower-triangular in 3x3
// blocks, and many of those blocks are zero (a free joint has 13 of 21), so the joint's columns,
// copied to Data's scratch block, are combined three at a time with the non-zero blocks only.
void ApplyCoordinateMapsByColumns(const Model& model, Data* d, Eigen::Ref<MatrixX> J,
                                  bool skip_spherical) {
  const int nv = model.nv();
  const Eigen::Index rows = J.rows();
  assert(rows <= d->map_scratch.rows());
  for (const int k : d->mapped_links) {
    const Link& L = model.link(k);
    const int m = L.nv;  // 3-column groups: m / 3 per variable block, m in all
    const CoordinateMap& Q = d->Q[k];
    auto in = d->map_scratch.topRows(rows);
    if (model.joint_type(k) == JointType::kSpherical) {
      if (!skip_spherical) MapSphericalColumns(Q, nv, L.idx_v, J);
      continue;
    }
    int col[6];
    for (int g = 0; g < m; ++g) {
      col[g] = (g / (m / 3)) * nv + L.idx_v + 3 * (g % (m / 3));
      in.middleCols<3>(3 * g) = J.middleCols<3>(col[g]);
    }
    for (int g = 0; g < m; ++g) {
      auto out = J.middleCols<3>(col[g]);
      out.setZero();
      for (int a = 0; a < m; ++a) {
        const Matrix3 B = Q.block<3, 3>(3 * a, 3 * g);
        if (!B.isZero(0.0)) out.noalias() += in.middleCols<3>(3 * a).lazyProduct(B);
      }
    }
  }
}

}  // namespace

void GetLinkMotionJacobian(const Model& model, const Data& d, int j, JacobianVariables vars,
                           Eigen::Ref<MatrixX> J) {
  const int nv = model.nv();
  assert(J.rows() == 18 && J.cols() == 3 * nv);
  J.setZero();
  const Transform& Aj = d.pose[j];
  const Vector6& Vj = d.V[j];
  for (int k = j; k >= 0; k = model.parent(k)) {
    const Link& L = model.link(k);
    for (int m = 0; m < L.nv; ++m) {
      const int c = L.idx_v + m;
      const WorldColumns w = Columns(d, c);
      const Vector6 s_j = Aj.ActInverse(w.s);
      J.col(c).segment<6>(0) = s_j;                                         // dalpha
      J.col(c).segment<6>(6) = Aj.ActInverse(w.t);                          // dv
      J.col(c).segment<6>(12) = Aj.ActInverse(w.u - MotionCross(Vj, w.t));  // dvdot
      J.col(nv + c).segment<6>(6) = s_j;
      J.col(nv + c).segment<6>(12) = Aj.ActInverse(w.y - MotionCross(Vj, w.s));
      J.col(2 * nv + c).segment<6>(12) = s_j;
    }
  }
  if (vars == JacobianVariables::kCoordinates) ApplyCoordinateMaps(model, d, J);
}

void GetLinkForceJacobian(const Model& model, const Data& d, int j, JacobianVariables vars,
                          Eigen::Ref<MatrixX> Lj) {
  assert(d.terms_with_dynamics);
  const int nv = model.nv();
  assert(Lj.rows() == 6 && Lj.cols() == 3 * nv);
  Lj.setZero();
  // df_j = H_j dx_j (Eqs. 61-62) with H_j = [O, D_j, M_j], in the world: D^w dv + M^w dvdot.
  const SpatialInertia& Mw = d.M_world[j];
  const Vector6& Vj = d.V[j];
  const Vector6 h = Mw * Vj;
  const Transform& Aj = d.pose[j];
  // D^w x = -([h.^] x + [V.]^T M^w x)
  auto Dw = [&](const Vector6& x) -> Vector6 {
    return -(MotionCrossTranspose(x, h) + MotionCrossTranspose(Vj, Mw * x));
  };
  for (int k = j; k >= 0; k = model.parent(k)) {
    const Link& L = model.link(k);
    for (int m = 0; m < L.nv; ++m) {
      const int c = L.idx_v + m;
      const WorldColumns w = Columns(d, c);
      Lj.col(c) = Aj.ActInverseForce(Dw(w.t) + Mw * (w.u - MotionCross(Vj, w.t)));
      Lj.col(nv + c) = Aj.ActInverseForce(Dw(w.s) + Mw * (w.y - MotionCross(Vj, w.s)));
      Lj.col(2 * nv + c) = Aj.ActInverseForce(Mw * w.s);
    }
  }
  if (vars == JacobianVariables::kCoordinates) ApplyCoordinateMaps(model, d, Lj);
}

void GetJointForceJacobian(const Model& model, const Data& d, int j, JacobianVariables vars,
                           Eigen::Ref<MatrixX> N) {
  assert(d.terms_with_dynamics);
  const int nv = model.nv();
  assert(N.rows() == 6 && N.cols() == 3 * nv);
  N.setZero();
  const Transform& Aj = d.pose[j];
  const SpatialInertia& Mc = d.Mc_world[j];
  // P_j = Dc_j - Mc_j [V_j.] = Mcdot_j - [hc_j.^] (see jacobian_terms.cc)
  const SpatialInertia& Mcdot = d.Mcdot_world[j];
  const Vector6& hc = d.hc_world[j];
  const auto P = [&](const Vector6& x) -> Vector6 {
    return Mcdot * x - MotionCrossTranspose(x, hc);
  };
  // k in P^(j): Hhat_j J_(j,k) (Eq. 78, first case); in the world
  // Dc_j (T) + Mc_j (U - [V_j.] T) = P_j T + Mc_j U, and likewise for the psi columns.
  for (int k = j; k >= 0; k = model.parent(k)) {
    const Link& L = model.link(k);
    for (int m = 0; m < L.nv; ++m) {
      const int c = L.idx_v + m;
      const WorldColumns w = Columns(d, c);
      N.col(c) = Aj.ActInverseForce(P(w.t) + Mc * w.u);
      N.col(nv + c) = Aj.ActInverseForce(P(w.s) + Mc * w.y);
      N.col(2 * nv + c) = Aj.ActInverseForce(Mc * w.s);
    }
  }
  // k in C(j), all descendants: A_k^{j-T} (Hhat_k J_(k,k) - [f_k^{p(k)}.^] T G_k) (second case).
  for (const int k : model.subtree(j)) {
    const Link& L = model.link(k);
    for (int m = 0; m < L.nv; ++m) {
      const int c = L.idx_v + m;
      for (int b = 0; b < 3; ++b)
        N.col(b * nv + c) = Aj.ActInverseForce(d.F.col(b * nv + c).head<6>());
    }
  }
  if (vars == JacobianVariables::kCoordinates) ApplyCoordinateMaps(model, d, N);
}

namespace {

// The coordinates of link k and of its subtree, [idx_v(k), *end), when the subtree's links follow
// k without a gap (always for chains, and for trees numbered depth first).
bool SubtreeCoordinates(const Model& model, int k, int* end) {
  const std::vector<int>& sub = model.subtree(k);
  const int last = sub.empty() ? k : sub.back();
  if (last - k != static_cast<int>(sub.size())) return false;
  *end = model.link(last).idx_v + model.link(last).nv;
  return true;
}

// Row `row` (a coordinate of link j) of the tangent torque Jacobian, written to `out` (3nv):
// ancestors and self by [b a] . [T; U], [b a] . [S; Y], a . S; descendants by S^T F (Eq. 78).
template <typename Row>
void TorqueRow(const Model& model, const Data& d, int j, int row, Row&& out) {
  const int nv = model.nv();
  const Eigen::Matrix<double, 12, 1> ba = d.BA.row(row).transpose();
  for (int k = j; k >= 0; k = model.parent(k)) {
    const Link& L = model.link(k);
    for (int c = L.idx_v; c < L.idx_v + L.nv; ++c) {
      out(c) = ba.dot(d.TU.col(c));
      out(nv + c) = ba.dot(d.SY.col(c));
      out(2 * nv + c) = ba.tail<6>().dot(d.SY.col(c).head<6>());
    }
  }
  const Vector6 s = d.SY.col(row).head<6>();
  const Link& Lj = model.link(j);
  int end = 0;
  if (SubtreeCoordinates(model, j, &end)) {
    const int begin = Lj.idx_v + Lj.nv;
    for (int b = 0; b < 3; ++b)
      out.segment(b * nv + begin, end - begin).noalias() =
          s.transpose() * d.F.middleCols(b * nv + begin, end - begin);
    return;
  }
  for (const int k : model.subtree(j)) {
    const Link& L = model.link(k);
    for (int c = L.idx_v; c < L.idx_v + L.nv; ++c) {
      out(c) = s.dot(d.F.col(c).head<6>());
      out(nv + c) = s.dot(d.F.col(nv + c).head<6>());
      out(2 * nv + c) = s.dot(d.F.col(2 * nv + c).head<6>());
    }
  }
}

}  // namespace

void GetTorqueJacobianRows(const Model& model, const Data& d, int j, JacobianVariables vars,
                           Eigen::Ref<MatrixX> dtau) {
  assert(d.terms_with_dynamics);
  const Link& Lj = model.link(j);
  assert(dtau.rows() == Lj.nv && dtau.cols() == 3 * model.nv());
  dtau.setZero();
  for (int r = 0; r < Lj.nv; ++r) TorqueRow(model, d, j, Lj.idx_v + r, dtau.row(r));
  internal::AddCoupledTorqueTerms(model, d, Lj.idx_v, Lj.nv, dtau);
  if (vars == JacobianVariables::kCoordinates) ApplyCoordinateMaps(model, d, dtau);
}

void GetTorqueJacobian(const Model& model, Data* d, JacobianVariables vars,
                       Eigen::Ref<MatrixX> dtau) {
  assert(d->terms_with_dynamics);
  const int nv = model.nv();
  assert(dtau.rows() == nv && dtau.cols() == 3 * nv);
  // Column by column: the rows of the column's own link and its subtree follow the ancestor
  // formula of Eq. 78, the rows of its strict ancestors the descendant formula, all other rows
  // are zero. On chains (and depth-first trees) the first set is a contiguous range of rows.
  // Columns run in link order, so an ancestor row's psidot entry is already known from the
  // symmetric mass matrix (the same product a_c . S_r).
  const bool chain = model.is_chain();
  if (!chain) dtau.setZero();
  const double* BA = d->BA.data();
  const double* ST = d->ST.data();
  const Eigen::Index stride = dtau.outerStride();
  const double* psidot_block = dtau.col(2 * nv).data();
  const internal::TorqueColumnKernels& kernels =
      internal::TorqueColumnKernelsFor(internal::SelectedIsa());
  // With coordinates, the columns of a spherical joint are mapped before the kernels run: each
  // column is linear in its terms (T, U; S, Y; F), so Q is applied to those (a few 6- and
  // 12-vectors) instead of to nv rows. The psidot entries of ancestor rows then come from S_r . F
  // (Eq. 78), not from the mass-matrix symmetry, which holds for tangent columns only.
  bool premap = false;
  if (vars == JacobianVariables::kCoordinates)
    for (const int k : d->mapped_links) premap |= model.joint_type(k) == JointType::kSpherical;
  double tu_m[12], sy_m[12], f_m[18];
  for (int k = 0; k < model.num_links(); ++k) {
    const Link& L = model.link(k);
    if (L.nv == 0) continue;
    int end = 0;
    const bool contiguous = SubtreeCoordinates(model, k, &end);
    const bool mapped = premap && model.joint_type(k) == JointType::kSpherical;
    for (int c = L.idx_v; c < L.idx_v + L.nv; ++c) {
      double* th = dtau.col(c).data();
      double* ps = dtau.col(nv + c).data();
      double* pd = dtau.col(2 * nv + c).data();
      const double* tu = d->TU.col(c).data();
      const double* sy = d->SY.col(c).data();
      const double* f0 = d->F.col(c).data();
      const double* f1 = d->F.col(nv + c).data();
      const double* f2 = d->F.col(2 * nv + c).data();
      if (mapped) {
        MapSphericalColumnTerms(d->Q[k], *d, nv, L.idx_v, c - L.idx_v, tu_m, sy_m, f_m);
        tu = tu_m, sy = sy_m, f0 = f_m, f1 = f_m + 6, f2 = f_m + 12;
      }
      if (contiguous) {
        kernels.subtree_rows(BA, nv, tu, sy, L.idx_v, end, th, ps, pd);
      } else {
        kernels.subtree_rows(BA, nv, tu, sy, L.idx_v, L.idx_v + L.nv, th, ps, pd);
        for (const int i : model.subtree(k)) {
          const Link& Li = model.link(i);
          kernels.subtree_rows(BA, nv, tu, sy, Li.idx_v, Li.idx_v + Li.nv, th, ps, pd);
        }
      }
      const auto ancestor_rows = [&](int r0, int r1) {
        kernels.ancestor_rows(ST, nv, f0, f1, r0, r1, th, ps);
        if (premap) {
          for (int r = r0; r < r1; ++r) {
            double x = 0.0;
            for (int l = 0; l < 6; ++l) x += ST[l * nv + r] * f2[l];
            pd[r] = x;
          }
        } else {
          for (int r = r0; r < r1; ++r) pd[r] = psidot_block[r * stride + c];
        }
      };
      if (chain) {
        ancestor_rows(0, L.idx_v);
      } else {
        // Runs of ancestors with adjacent coordinates (a limb's chain) in one call each.
        int r1 = -1, r0 = -1;
        for (int a = L.parent; a >= 0; a = model.parent(a)) {
          const Link& La = model.link(a);
          if (La.nv == 0) continue;
          if (La.idx_v + La.nv == r0) {
            r0 = La.idx_v;
            continue;
          }
          if (r0 >= 0) ancestor_rows(r0, r1);
          r0 = La.idx_v;
          r1 = La.idx_v + La.nv;
        }
        if (r0 >= 0) ancestor_rows(r0, r1);
      }
    }
  }
  internal::AddCoupledTorqueTerms(model, *d, 0, nv, dtau);
  if (vars == JacobianVariables::kCoordinates)
    ApplyCoordinateMapsByColumns(model, d, dtau, /*skip_spherical=*/premap);
}

void GetTorqueJacobianTransposeProduct(const Model& model, Data* d,
                                       const Eigen::Ref<const VectorX>& g, JacobianVariables vars,
                                       Eigen::Ref<VectorX> out) {
  assert(d->terms_with_dynamics);
  const int nv = model.nv(), n = model.num_links();
  assert(g.size() == nv && out.size() == 3 * nv);
  // Subtree sums G_k = sum_{rows r of links in subtree(k) and k} g_r [b_r a_r].
  for (int k = n - 1; k >= 0; --k) {
    const Link& L = model.link(k);
    Eigen::Matrix<double, 12, 1>& G = d->subtree_ba[k];
    G.setZero();
    for (int r = L.idx_v; r < L.idx_v + L.nv; ++r) G += g[r] * d->BA.row(r).transpose();
    for (const int c : model.children(k)) G += d->subtree_ba[c];
  }
  // Path sums H_k = sum_{rows r of strict ancestors of k} g_r S_r.
  for (int k = 0; k < n; ++k) {
    const int p = model.parent(k);
    Vector6& H = d->path_s[k];
    H.setZero();
    if (p < 0) continue;
    H = d->path_s[p];
    const Link& Lp = model.link(p);
    for (int r = Lp.idx_v; r < Lp.idx_v + Lp.nv; ++r) H += g[r] * d->SY.col(r).head<6>();
  }
  for (int k = 0; k < n; ++k) {
    const Link& L = model.link(k);
    const Eigen::Matrix<double, 12, 1>& G = d->subtree_ba[k];
    const Vector6& H = d->path_s[k];
    for (int c = L.idx_v; c < L.idx_v + L.nv; ++c) {
      out[c] = G.dot(d->TU.col(c)) + H.dot(d->F.col(c).head<6>());
      out[nv + c] = G.dot(d->SY.col(c)) + H.dot(d->F.col(nv + c).head<6>());
      out[2 * nv + c] =
          G.tail<6>().dot(d->SY.col(c).head<6>()) + H.dot(d->F.col(2 * nv + c).head<6>());
    }
  }
  for (std::size_t e = 0; e < d->coupled_links.size(); ++e) {
    const Link& L = model.link(d->coupled_links[e]);
    for (int m = 0; m < L.nv; ++m)
      for (int r = 0; r < L.nv; ++r)
        out[L.idx_v + m] += g[L.idx_v + r] * d->coupled_dtau_dq[e](r, m);
  }
  if (vars == JacobianVariables::kCoordinates) {
    // out^T <- out^T blockdiag(Q)
    for (int k = 0; k < n; ++k) {
      const JointType type = model.joint_type(k);
      const int iv = model.link(k).idx_v;
      Eigen::Map<Eigen::RowVectorXd> row(out.data(), 3 * nv);
      if (type == JointType::kSpherical) MapRow<3>(d->Q[k], nv, iv, row);
      if (type == JointType::kFree) MapRow<6>(d->Q[k], nv, iv, row);
    }
  }
}

MatrixX LinkMotionJacobianBlock(const Model& model, const Data& d, int j, int k) {
  const Link& L = model.link(k);
  MatrixX J = MatrixX::Zero(18, 3 * L.nv);
  if (!model.IsAncestorOrSelf(k, j)) return J;                   // s_(j,k) = 0 (Eq. 33)
  const Matrix6 A = (d.pose[j].Inverse() * d.pose[k]).Matrix();  // A_j^{k-1}: frame k -> frame j
  const Vector6 vhat = d.v[k] - d.v_rel[k];                      // Eq. 88
  const Vector6 vdothat = d.vdot[k] - d.vdot_rel[k] - MotionCross(vhat, d.v_rel[k]);  // Eq. 89
  const Vector6 v_kj = d.v[k] - (d.pose[k].Inverse() * d.pose[j]).Act(d.v[j]);        // v_k^j
  const Matrix6 X2 = A * MotionCross(vhat);                                           // Eq. 85
  const Matrix6 X3 = A * MotionCross(vhat + v_kj);                                    // Eq. 86
  const Matrix6 X4 =
      A * (MotionCross(vdothat) + MotionCross(v_kj - d.v_rel[k]) * MotionCross(vhat));  // Eq. 87
  const int n = L.nv;
  const bool coupled = model.joint_type(k) == JointType::kCoupled;
  const MotionSubspace K =
      coupled ? MotionSubspace(d.coupled[d.coupled_index[k]].K.leftCols(n)) : model.K(k);
  J.block(0, 0, 6, n) = A * K;
  J.block(6, 0, 6, n) = X2 * K;
  J.block(6, n, 6, n) = A * K;
  J.block(12, 0, 6, n) = X4 * K;
  J.block(12, n, 6, n) = X3 * K;
  J.block(12, 2 * n, 6, n) = A * K;
  if (coupled) {
    // The variations of v_rel = K qd and vdot_rel enter as a joint velocity and acceleration
    // change would (docs/design/coupled_joint.md): q columns B (velocity) and C, qd columns D.
    const CoupledJointMotion& m = d.coupled[d.coupled_index[k]];
    J.block(6, 0, 6, n) += A * m.B.leftCols(n);
    J.block(12, 0, 6, n) += X3 * m.B.leftCols(n) + A * m.C.leftCols(n);
    J.block(12, n, 6, n) += A * m.D.leftCols(n);
  }
  return J;
}

}  // namespace motid
