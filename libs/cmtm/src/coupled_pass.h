// The coupled joint (CoupledJoint) in the recursions and the Jacobian terms (private header).
//
// The joint's coordinates are its own tangent variables (theta = q, psi = qd, psidot = qdd), so its
// coordinate map is the identity; what K(q) adds is folded into the world-frame columns
// (S, Y, T, U) that every Jacobian reads (docs/design/coupled_joint.md):
//   q_m:   S = A K_m,  T = [V_p.] S + A B_m,  U = [W_p.] S + [V_p.][V_p.] S + Y(A B_m) + A C_m
//   qd_m:  Y = [(V_p + V).] S + A D_m
// with Y(x) = [(V_p + V).] x, and the torque rows get (dK_r/dq_m)^T f_joint.
#pragma once

#include <cassert>
#include <variant>

#include "motid/cmtm/data.h"
#include "motid/model/coupled_joint.h"
#include "motid/model/model.h"
#include "motid/spatial/motion.h"

namespace motid::internal {

/// The joint's motion at (q, qd, qdd) (pointers to the model's full vectors) into Data: psi = qd,
/// psidot = qdd, v_rel, vdot_rel and Data::coupled.
inline const CoupledJointMotion& SetCoupledJointMotion(const Model& model, int i, const double* q,
                                                       const double* qd, const double* qdd,
                                                       Data* data) {
  const Link& L = model.link(i);
  const int iv = L.idx_v;
  assert(data->coupled_index[i] >= 0);
  CoupledJointMotion& m = data->coupled[data->coupled_index[i]];
  ComputeCoupledJointMotion(*std::get_if<CoupledJoint>(&L.joint), q + iv, qd + iv, qdd + iv, &m);
  for (int k = 0; k < L.nv; ++k) {
    data->psi[iv + k] = qd[iv + k];
    data->psidot[iv + k] = qdd[iv + k];
  }
  data->v_rel[i] = m.v_rel;
  data->vdot_rel[i] = m.vdot_rel;
  return m;
}

/// tau = K(q)^T f (Eq. 39) into out[0 .. n).
inline void CoupledKTranspose(const Model& model, int i, const Data& data, const Vector6& f,
                              double* out) {
  const CoupledJointMotion& m = data.coupled[data.coupled_index[i]];
  for (int k = 0; k < model.link(i).nv; ++k) out[k] = m.K.col(k).dot(f);
}

/// World twist V and its rate W of link i, and the columns SY, TU of its coordinates, for world
/// pose A and the parent's Vp, Wp (after SetCoupledJointMotion).
inline void CoupledColumns(const Model& model, int i, const Transform& A, const Vector6& Vp,
                           const Vector6& Wp, Data* data, Vector6* V, Vector6* W) {
  const Link& L = model.link(i);
  const CoupledJointMotion& m = data->coupled[data->coupled_index[i]];
  const Vector6 Spsi = A.Act(m.v_rel);
  *V = Vp + Spsi;
  *W = Wp + MotionCross(Vp, Spsi) + A.Act(m.vdot_rel);
  const Vector6 Vsum = Vp + *V;
  for (int k = 0; k < L.nv; ++k) {
    const int c = L.idx_v + k;
    const Vector6 s = A.Act(m.K.col(k));
    const Vector6 sB = A.Act(m.B.col(k));
    const Vector6 t = MotionCross(Vp, s);
    data->SY.col(c).head<6>() = s;
    data->SY.col(c).tail<6>() = MotionCross(Vsum, s) + A.Act(m.D.col(k));
    data->TU.col(c).head<6>() = t + sB;
    data->TU.col(c).tail<6>() =
        MotionCross(Wp, s) + MotionCross(Vp, t) + MotionCross(Vsum, sB) + A.Act(m.C.col(k));
  }
}

/// Data::coupled_dtau_dq of link i from its joint force f_joint (link frame).
inline void CoupledTorqueTerms(const Model& model, int i, Data* data) {
  const int e = data->coupled_index[i];
  const CoupledJointMotion& m = data->coupled[e];
  const Vector6& f = data->f_joint[i];
  Matrix6& E = data->coupled_dtau_dq[e];
  const int n = model.link(i).nv;
  for (int mm = 0; mm < n; ++mm)
    for (int r = 0; r < n; ++r) E(r, mm) = m.dK[mm].col(r).dot(f);
}

/// dtau += the K(q) terms, for a torque Jacobian whose row 0 is coordinate `row0` and which holds
/// `rows` rows (columns [q | qd | qdd]).
template <typename Out>
void AddCoupledTorqueTerms(const Model& model, const Data& data, int row0, int rows, Out&& dtau) {
  for (std::size_t e = 0; e < data.coupled_links.size(); ++e) {
    const Link& L = model.link(data.coupled_links[e]);
    if (L.idx_v < row0 || L.idx_v + L.nv > row0 + rows) continue;
    for (int r = 0; r < L.nv; ++r)
      for (int mm = 0; mm < L.nv; ++mm)
        dtau(L.idx_v - row0 + r, L.idx_v + mm) += data.coupled_dtau_dq[e](r, mm);
  }
}

}  // namespace motid::internal
