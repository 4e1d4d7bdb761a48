// The O(N) preparation of all Jacobians in the world frame.
//
// With V_k = A_k v_k, W_k = A_k vdot_k and S_k = A_k K_k, the Appendix-B blocks of J_(j,k)
// (Eqs. 84-87, 87 corrected), mapped to the world by A_j, read
//   A_j X2 K = [V_p.] S_k                               =: T_k
//   A_j X3 K = [(V_p + V_k - V_j).] S_k                 =  Y_k - [V_j.] S_k
//   A_j X4 K = [W_p.] S_k + [(V_p - V_j).][V_p.] S_k    =  U_k - [V_j.] T_k
// (A_k vhat_k = V_p, A_k vdothat_k = W_p, A_k v_k^j = V_k - V_j, A_k K psi_k = V_k - V_p), so the
// columns of joint k depend on the row link j only through [V_j.].
//
// The composites Mhat (97) and Dhat (98) become Mc = A^-T Mhat A^-1 and Dc = A^-T Dhat A^-1 with
//   Dc_j = D^w_j + sum_{c in C(j)} (Dc_c - Mc_c [(V_c - V_j).]),  D^w = -([(M^w V).^] + [V.]^T
//   M^w).
// Every Jacobian needs Dc_j only through P_j = Dc_j - Mc_j [V_j.], and the recursion gives
//   P_j = sum_{i in subtree(j)} E_i,   E_i = -[h_i.^] - (B_i + B_i^T),  B_i = M^w_i [V_i.],
// with h_i = M^w_i V_i: a plain subtree sum of a symmetric part and a force-cross part.
#include "motid/cmtm/jacobians.h"

#include "kinematic_pass.h"
#include "motid/spatial/motion.h"

namespace motid {

void ComputeJacobianTerms(const Model& model, const Eigen::Ref<const VectorX>& q,
                          const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd,
                          JacobianTermsKind kind, Data* data) {
  assert(q.size() == model.nv() && qd.size() == model.nv() && qdd.size() == model.nv());
  const bool dynamics = kind == JacobianTermsKind::kDynamics;
  const Vector6 vdot0 = dynamics ? internal::GravityBaseAcceleration(model) : Vector6::Zero();
  data->gravity_in_vdot = dynamics;
  data->terms_with_dynamics = dynamics;
  const int n = model.num_links();

  // Forward: the Newton-Euler recursion in the world frame, where V = A v and its time derivative
  // W = A vdot obey V_i = V_p + S_i psi_i, W_i = W_p + [V_i.] S_i psi_i + S_i psidot_i, and the
  // link force A^-T f_i has the form of Eq. 13 with the world inertia; with it the columns S, Y, T,
  // U and the per-link terms of P.
  for (int i = 0; i < n; ++i) {
    const Link& L = model.link(i);
    const int iv = L.idx_v;
    const int p = L.parent;
    Transform& rel = data->pose_rel[i];
    internal::RelativePose(model, i, q.data() + iv, &rel);
    Transform& A = data->pose[i];
    A = p < 0 ? rel : data->pose[p] * rel;
    internal::JointVelocity(model, i, q.data() + iv, qd.data() + iv, qdd.data() + iv,
                            data->psi.data() + iv, data->psidot.data() + iv);
    data->v_rel[i] = internal::ApplyK(model, i, data->psi.data() + iv);
    data->vdot_rel[i] = internal::ApplyK(model, i, data->psidot.data() + iv);
    const Vector6 Vp = p < 0 ? Vector6::Zero() : data->V[p];
    const Vector6 Wp = p < 0 ? vdot0 : data->W[p];
    Vector6 Spsi = Vector6::Zero(), Spsidot = Vector6::Zero();
    for (int k = 0; k < L.nv; ++k) {
      const int c = iv + k;
      Vector6 s;
      if (model.joint_type(i) == JointType::kRevolute) {
        s.tail<3>().noalias() = A.R * model.joint_axis(i);
        s.head<3>() = A.p.cross(s.tail<3>());
      } else {
        s = A.Act(model.K(i).col(k));
      }
      Spsi += s * data->psi[c];
      Spsidot += s * data->psidot[c];
      data->SY.col(c).head<6>() = s;
    }
    const Vector6 V = Vp + Spsi;
    const Vector6 W = Wp + MotionCross(Vp, Spsi) + Spsidot;
    data->V[i] = V;
    data->W[i] = W;
    data->v[i] = A.ActInverse(V);
    data->vdot[i] = A.ActInverse(W);
    const Vector6 Vsum = Vp + V;
    for (int c = iv; c < iv + L.nv; ++c) {
      const Vector6 s = data->SY.col(c).head<6>();
      const Vector6 t = MotionCross(Vp, s);
      data->SY.col(c).tail<6>() = MotionCross(Vsum, s);
      data->TU.col(c).head<6>() = t;
      data->TU.col(c).tail<6>() = MotionCross(Wp, s) + MotionCross(Vp, t);
    }
    const JointType type = model.joint_type(i);
    if (type == JointType::kSpherical || type == JointType::kFree)
      ComputeCoordinateMap(L.joint, q.data() + iv, qd.data() + iv, qdd.data() + iv, &data->Q[i]);
    if (dynamics) {
      const SpatialInertia Mw = L.inertia.Transformed(A.R, A.p);
      data->M_world[i] = Mw;
      data->Mc_world[i] = Mw;
      const Vector6 h = Mw * V;
      const Vector6 fw = Mw * W - MotionCrossTranspose(V, h);  // Eq. 13 in the world frame
      data->f[i] = A.ActInverseForce(fw);
      data->f_joint_world[i] = fw;
      const Matrix6 B = InertiaTimesMotionCross(Mw, V);
      data->Psym_world[i] = -(B + B.transpose());
      data->hc_world[i] = h;
    }
  }
  if (!dynamics) return;

  // Backward: joint forces and torques (Eqs. 38, 39: in the world frame the child's force adds
  // without a transform), subtree sums (Eqs. 97, 98), torque-row factors and descendant force
  // columns (Eq. 78).
  const int nv = model.nv();
  for (int i = n - 1; i >= 0; --i) {
    const Link& L = model.link(i);
    const SpatialInertia& Mc = data->Mc_world[i];
    const Matrix6& Psym = data->Psym_world[i];
    const Vector6& hc = data->hc_world[i];
    const Vector6& fj = data->f_joint_world[i];
    data->f_joint[i] = data->pose[i].ActInverseForce(fj);
    for (int k = 0; k < L.nv; ++k) {
      const int c = L.idx_v + k;
      const Vector6 s = data->SY.col(c).head<6>();
      const Vector6 y = data->SY.col(c).tail<6>();
      const Vector6 t = data->TU.col(c).head<6>();
      const Vector6 u = data->TU.col(c).tail<6>();
      data->tau[c] = s.dot(fj);
      const Vector6 a = Mc * s;
      const Vector6 Ss = Psym * s;
      const Vector6 hs = MotionCrossTranspose(s, hc);  // [hc.^] s
      // theta: P t + Mc u - [fj.^] s; psi: P s + Mc y; psidot: Mc s (with P = Psym - [hc.^])
      data->F.col(c) =
          Psym * t - MotionCrossTranspose(t, hc) + Mc * u - MotionCrossTranspose(s, fj);
      data->F.col(nv + c) = Ss - hs + Mc * y;
      data->F.col(2 * nv + c) = a;
      data->BA.row(c).head<6>() = (Ss + hs).transpose();  // b = P^T s
      data->BA.row(c).tail<6>() = a.transpose();
    }
    const int p = L.parent;
    if (p >= 0) {
      data->Mc_world[p] = data->Mc_world[p] + Mc;
      data->Psym_world[p] += Psym;
      data->hc_world[p] += hc;
      data->f_joint_world[p] += fj;
    }
  }
}

}  // namespace motid
