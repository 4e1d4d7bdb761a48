// The O(N) preparation of all Jacobians in the world frame.
//
// With V_k = A_k v_k, W_k = A_k vdot_k and S_k = A_k K_k, the Appendix-B blocks of J_(j,k)
// (Eqs. 84-87, 87 corrected), mapped to the world by A_j, read
//   A_j X2 K = [V_p.] S_k                               =: T_k
//   A_j X3 K = [(V_p + V_k - V_j).] S_k                 =  Y_k - [V_j.] S_k
//   A_j X4 K = [W_p.] S_k + [(V_p - V_j).][V_p.] S_k    =  U_k - [V_j.] T_k
// (A_k vhat_k = V_p, A_k vdothat_k = W_p, A_k v_k^j = V_k - V_j, A_k K psi_k = V_k - V_p), so the
// columns of joint k depend on the row link j only through [V_j.]. For a 1-DOF joint
// [S_k.] S_k = 0, so V_k = V_p + S_k psi_k gives Y_k = 2 T_k.
//
// The composites Mhat (97) and Dhat (98) become Mc = A^-T Mhat A^-1 and Dc = A^-T Dhat A^-1 with
//   Dc_j = D^w_j + sum_{c in C(j)} (Dc_c - Mc_c [(V_c - V_j).]),  D^w = -([(M^w V).^] + [V.]^T
//   M^w).
// Every Jacobian needs Dc_j only through P_j = Dc_j - Mc_j [V_j.], and the recursion gives
//   P_j = sum_{i in subtree(j)} E_i,   E_i = -[h_i.^] - (B_i + B_i^T),  B_i = M^w_i [V_i.],
// with h_i = M^w_i V_i: a subtree sum of a force-cross part and -(B_i + B_i^T), which is the time
// derivative of the world inertia M^w_i (InertiaRate): a zero-mass spatial inertia, so the sum
// is kept as 9 numbers and applied like an inertia.
#include <cassert>

#include "isa.h"
#include "kinematic_pass.h"
#include "motid/cmtm/jacobians.h"
#include "world_ops.h"

namespace motid {

namespace {

using internal::Inertia;
using internal::V3;
using internal::V6;

inline V6 Load6(const Vector6& v) { return internal::Load6(v.data()); }
inline void Store6(const V6& v, Vector6* out) { internal::Store6(v, out->data()); }

// The pass; instantiated below for each instruction set.
MOTID_FORCE_INLINE void TermsPass(const Model& model, const Eigen::Ref<const VectorX>& q,
                                  const Eigen::Ref<const VectorX>& qd,
                                  const Eigen::Ref<const VectorX>& qdd, JacobianTermsKind kind,
                                  Data* data) {
  const bool dynamics = kind == JacobianTermsKind::kDynamics;
  const Vector6 vdot0 = dynamics ? internal::GravityBaseAcceleration(model) : Vector6::Zero();
  data->gravity_in_vdot = dynamics;
  data->terms_with_dynamics = dynamics;
  const int n = model.num_links();
  const int nv = model.nv();
  double* const SY = data->SY.data();
  double* const TU = data->TU.data();
  double* const ST = data->ST.data();

  // Forward: the Newton-Euler recursion in the world frame, where V = A v and its time derivative
  // W = A vdot obey V_i = V_p + S_i psi_i, W_i = W_p + [V_p.] S_i psi_i + S_i psidot_i (as
  // [V_i.] S_i psi_i = [V_p.] S_i psi_i), and the link force A^-T f_i has the form of Eq. 13 with
  // the world inertia; with it the columns S, Y, T, U and the per-link terms of P.
  for (int i = 0; i < n; ++i) {
    const Link& L = model.link(i);
    const int iv = L.idx_v;
    const int p = L.parent;
    const JointType type = model.joint_type(i);
    Transform& rel = data->pose_rel[i];
    if (type == JointType::kRevolute)
      internal::RelativePose(model, i, q.data() + iv, &rel);
    else
      internal::RelativePoseAndRates(model, i, q.data() + iv, qd.data() + iv, qdd.data() + iv, &rel,
                                     data->psi.data() + iv, data->psidot.data() + iv);
    Transform& A = data->pose[i];
    if (p < 0) {
      A = rel;
    } else {
      const Transform& Ap = data->pose[p];
      A.R.noalias() = Ap.R * rel.R;
      A.p.noalias() = Ap.R * rel.p;
      A.p += Ap.p;
    }
    const double* R = A.R.data();
    const V3 pos = internal::Load(A.p.data());
    const V6 Vp = p < 0 ? V6{} : Load6(data->V[p]);
    const V6 Wp = Load6(p < 0 ? vdot0 : data->W[p]);
    V6 V, W;
    if (type == JointType::kRevolute) {
      // One column: S = [p x a; a] with the world axis a; Y = 2 T.
      const double qdi = qd[iv], qddi = qdd[iv];
      const Vector3& axis = model.joint_axis(i);
      data->psi[iv] = qdi;
      data->psidot[iv] = qddi;
      Vector6& v_rel = data->v_rel[i];
      v_rel.head<3>().setZero();
      v_rel.tail<3>() = axis * qdi;
      Vector6& vdot_rel = data->vdot_rel[i];
      vdot_rel.head<3>().setZero();
      vdot_rel.tail<3>() = axis * qddi;
      V6 s;
      s.a = internal::Mul(R, internal::Load(axis.data()));
      s.l = internal::Cross(pos, s.a);
      const V6 t = internal::MotionCross(Vp, s);
      const V6 u = internal::MotionCross(Wp, s) + internal::MotionCross(Vp, t);
      V = Vp + qdi * s;
      W = Wp + qdi * t + qddi * s;
      internal::Store6(s, SY + 12 * iv);
      internal::Store6(2.0 * t, SY + 12 * iv + 6);
      internal::Store6(t, TU + 12 * iv);
      internal::Store6(u, TU + 12 * iv + 6);
    } else if (type == JointType::kCoupled) {
      internal::SetCoupledJointMotion(model, i, q.data(), qd.data(), qdd.data(), data);
      Vector6 Ve, We;
      Vector6 Vpe, Wpe;
      internal::Store6(Vp, Vpe.data());
      internal::Store6(Wp, Wpe.data());
      internal::CoupledColumns(model, i, A, Vpe, Wpe, data, &Ve, &We);
      V = Load6(Ve);
      W = Load6(We);
    } else {
      data->v_rel[i] = internal::ApplyK(model, i, data->psi.data() + iv);
      data->vdot_rel[i] = internal::ApplyK(model, i, data->psidot.data() + iv);
      V6 Spsi{}, Spsidot{};
      for (int k = 0; k < L.nv; ++k) {
        const int c = iv + k;
        // S = A K: the columns of K are unit vectors for spherical and free joints.
        V6 s;
        if (type == JointType::kSpherical || (type == JointType::kFree && k >= 3)) {
          s.a = internal::Load(R + 3 * (k % 3));
          s.l = internal::Cross(pos, s.a);
        } else if (type == JointType::kFree) {
          s.l = internal::Load(R + 3 * k);
          s.a = V3{};
        } else {
          s = Load6(A.Act(model.K(i).col(k)));
        }
        Spsi = Spsi + data->psi[c] * s;
        Spsidot = Spsidot + data->psidot[c] * s;
        internal::Store6(s, SY + 12 * c);
      }
      V = Vp + Spsi;
      W = Wp + internal::MotionCross(Vp, Spsi) + Spsidot;
      const V6 Vsum = Vp + V;
      for (int c = iv; c < iv + L.nv; ++c) {
        const V6 s = internal::Load6(SY + 12 * c);
        const V6 t = internal::MotionCross(Vp, s);
        internal::Store6(internal::MotionCross(Vsum, s), SY + 12 * c + 6);
        internal::Store6(t, TU + 12 * c);
        internal::Store6(internal::MotionCross(Wp, s) + internal::MotionCross(Vp, t),
                         TU + 12 * c + 6);
      }
      if (type == JointType::kSpherical || type == JointType::kFree)
        ComputeCoordinateMap(L.joint, q.data() + iv, qd.data() + iv, qdd.data() + iv, &data->Q[i]);
    }
    for (int c = iv; c < iv + L.nv; ++c)
      for (int r = 0; r < 6; ++r) ST[r * nv + c] = SY[12 * c + r];
    Store6(V, &data->V[i]);
    Store6(W, &data->W[i]);
    Store6(internal::ActInverse(R, pos, V), &data->v[i]);
    Store6(internal::ActInverse(R, pos, W), &data->vdot[i]);
    if (dynamics) {
      const Inertia Mw = internal::Transformed(internal::Load(L.inertia), R, pos);
      const V6 h = internal::Apply(Mw, V);
      // Eq. 13 in the world frame
      const V6 fw = internal::Apply(Mw, W) - internal::MotionCrossTranspose(V, h);
      Store6(internal::ActInverseForce(R, pos, fw), &data->f[i]);
      Store6(fw, &data->f_joint_world[i]);
      Store6(h, &data->hc_world[i]);
      data->M_world[i] = internal::ToSpatialInertia(Mw);
      data->Mc_world[i] = data->M_world[i];
      data->Mcdot_world[i] = internal::ToSpatialInertia(internal::Rate(Mw, V));
    }
  }
  if (!dynamics) return;

  // Backward: joint forces and torques (Eqs. 38, 39: in the world frame the child's force adds
  // without a transform), subtree sums (Eqs. 97, 98), torque-row factors and descendant force
  // columns (Eq. 78).
  double* const F = data->F.data();
  double* const BA = data->BA.data();
  for (int i = n - 1; i >= 0; --i) {
    const Link& L = model.link(i);
    const Inertia Mc = internal::Load(data->Mc_world[i]);
    const Inertia Mcdot = internal::Load(data->Mcdot_world[i]);
    const V6 hc = Load6(data->hc_world[i]);
    const V6 fj = Load6(data->f_joint_world[i]);
    Store6(internal::ActInverseForce(data->pose[i].R.data(), internal::Load(data->pose[i].p.data()),
                                     fj),
           &data->f_joint[i]);
    if (model.joint_type(i) == JointType::kCoupled) internal::CoupledTorqueTerms(model, i, data);
    for (int c = L.idx_v; c < L.idx_v + L.nv; ++c) {
      const V6 s = internal::Load6(SY + 12 * c), y = internal::Load6(SY + 12 * c + 6);
      const V6 t = internal::Load6(TU + 12 * c), u = internal::Load6(TU + 12 * c + 6);
      data->tau[c] = internal::Dot(s, fj);
      const V6 a = internal::Apply(Mc, s);
      const V6 Ss = internal::ApplyMassless(Mcdot, s);
      const V6 hs = internal::MotionCrossTranspose(s, hc);  // [hc.^] s
      // theta: P t + Mc u - [fj.^] s; psi: P s + Mc y; psidot: Mc s (P = Mcdot - [hc.^])
      internal::Store6(internal::ApplyMassless(Mcdot, t) - internal::MotionCrossTranspose(t, hc) +
                           internal::Apply(Mc, u) - internal::MotionCrossTranspose(s, fj),
                       F + 6 * c);
      internal::Store6(Ss - hs + internal::Apply(Mc, y), F + 6 * (nv + c));
      internal::Store6(a, F + 6 * (2 * nv + c));
      const V6 b = Ss + hs;  // P^T s
      double ba[12];
      internal::Store6(b, ba);
      internal::Store6(a, ba + 6);
      for (int r = 0; r < 12; ++r) BA[r * nv + c] = ba[r];
    }
    const int p = L.parent;
    if (p >= 0) {
      data->Mc_world[p] += data->Mc_world[i];
      data->Mcdot_world[p] += data->Mcdot_world[i];
      data->hc_world[p] += data->hc_world[i];
      data->f_joint_world[p] += data->f_joint_world[i];
    }
  }
}

void TermsBaseline(const Model& model, const Eigen::Ref<const VectorX>& q,
                   const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd,
                   JacobianTermsKind kind, Data* data) {
  TermsPass(model, q, qd, qdd, kind, data);
}

#ifdef MOTID_HAVE_AVX2_KERNELS
MOTID_TARGET_AVX2 void TermsAvx2(const Model& model, const Eigen::Ref<const VectorX>& q,
                                 const Eigen::Ref<const VectorX>& qd,
                                 const Eigen::Ref<const VectorX>& qdd, JacobianTermsKind kind,
                                 Data* data) {
  TermsPass(model, q, qd, qdd, kind, data);
}
#endif

}  // namespace

namespace internal {

void ComputeJacobianTermsFor(Isa isa, const Model& model, const Eigen::Ref<const VectorX>& q,
                             const Eigen::Ref<const VectorX>& qd,
                             const Eigen::Ref<const VectorX>& qdd, JacobianTermsKind kind,
                             Data* data) {
  assert(q.size() == model.nv() && qd.size() == model.nv() && qdd.size() == model.nv());
  CheckDataIsFor(model, *data);
#ifdef MOTID_HAVE_AVX2_KERNELS
  if (isa == Isa::kAvx2Fma) {
    assert(Avx2FmaAvailable());
    TermsAvx2(model, q, qd, qdd, kind, data);
    return;
  }
#endif
  (void)isa;
  TermsBaseline(model, q, qd, qdd, kind, data);
}

}  // namespace internal

void ComputeJacobianTerms(const Model& model, const Eigen::Ref<const VectorX>& q,
                          const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd,
                          JacobianTermsKind kind, Data* data) {
  internal::ComputeJacobianTermsFor(internal::SelectedIsa(), model, q, qd, qdd, kind, data);
}

}  // namespace motid
