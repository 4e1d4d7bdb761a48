#include "motid/cmtm/external_wrenches.h"

#include <cassert>
#include <vector>

#include "kinematic_pass.h"

namespace motid {

const VectorX& ComputeInverseDynamics(const Model& model, const Eigen::Ref<const VectorX>& q,
                                      const Eigen::Ref<const VectorX>& qd,
                                      const Eigen::Ref<const VectorX>& qdd,
                                      std::span<const ExternalWrench> wrenches, Data* data) {
  assert(q.size() == model.nv() && qd.size() == model.nv() && qdd.size() == model.nv());
  internal::ForwardPass<true, true>(model, q.data(), qd.data(), qdd.data(),
                                    internal::GravityBaseAcceleration(model), data);
  data->gravity_in_vdot = true;
  for (const ExternalWrench& w : wrenches) {
    assert(w.link >= 0 && w.link < model.num_links());
    // The wrench about the world origin, then in the link frame: f_joint holds what the joint
    // must supply, so the environment's share is taken off.
    Vector6 wrench;
    wrench.head<3>() = w.force;
    wrench.tail<3>() = w.point.cross(w.force) + w.moment;
    data->f_joint[w.link] -= w.in_link_frame ? wrench : data->pose[w.link].ActInverseForce(wrench);
  }
  internal::BackwardForcePass(model, data);
  return data->tau;
}

namespace {

// [s x*] F for a twist s = [v; w] and a wrench F = [f; n]: [w x f; v x f + w x n].
Vector6 ForceCross(const Vector6& s, const Vector6& F) {
  Vector6 out;
  out.head<3>() = s.tail<3>().cross(F.head<3>());
  out.tail<3>() = s.head<3>().cross(F.head<3>()) + s.tail<3>().cross(F.tail<3>());
  return out;
}

}  // namespace

// tau_j's share of the loads is -s_j^T E_j, E_j the loads of the subtree of j's link as wrenches
// about the world origin. A world-fixed load changes it only through s_j, which turns with every
// joint c above (and at) j: d/dtheta_c = s_j^T [s_c x*] G_j. A load fixed in a link turns with it,
// which cancels that term (adjoint invariance) and adds -s_j^T [s_c x*] B_c for joints c below j.
// Within one coupled joint K(q) also changes: -(dK_j/dq_c)^T E_j in the link frame.
void AddExternalWrenchTorqueJacobian(const Model& model, const Data& data,
                                     std::span<const ExternalWrench> wrenches,
                                     JacobianVariables vars, Eigen::Ref<MatrixX> dtau_dq) {
  const int n = model.num_links(), nv = model.nv();
  assert(dtau_dq.rows() == nv && dtau_dq.cols() == nv);
  if (wrenches.empty()) return;
  // Subtree sums of world-fixed (G) and link-fixed (B) loads, world frame about the origin.
  std::vector<Vector6> G(static_cast<std::size_t>(n), Vector6::Zero()),
      B(static_cast<std::size_t>(n), Vector6::Zero());
  for (const ExternalWrench& w : wrenches) {
    Vector6 wrench;
    wrench.head<3>() = w.force;
    wrench.tail<3>() = w.point.cross(w.force) + w.moment;
    if (w.in_link_frame)
      B[static_cast<std::size_t>(w.link)] += data.pose[w.link].ActForce(wrench);
    else
      G[static_cast<std::size_t>(w.link)] += wrench;
  }
  for (int i = n - 1; i > 0; --i) {
    const int p = model.parent(i);
    if (p < 0) continue;
    G[static_cast<std::size_t>(p)] += G[static_cast<std::size_t>(i)];
    B[static_cast<std::size_t>(p)] += B[static_cast<std::size_t>(i)];
  }
  const bool map = vars == JacobianVariables::kCoordinates && !data.mapped_links.empty();
  MatrixX scratch;
  if (map) scratch = MatrixX::Zero(nv, nv);
  Eigen::Ref<MatrixX> out = map ? Eigen::Ref<MatrixX>(scratch) : dtau_dq;
  auto s = [&](int c) { return Vector6(data.SY.col(c).head<6>()); };
  for (int j = 0; j < n; ++j) {
    const Link& Lj = model.link(j);
    if (Lj.nv == 0) continue;
    const Vector6& Gj = G[static_cast<std::size_t>(j)];
    const Vector6 Ej = Gj + B[static_cast<std::size_t>(j)];
    for (int r = Lj.idx_v; r < Lj.idx_v + Lj.nv; ++r) {
      const Vector6 sr = s(r);
      // Joints at and above j: the turning axis against the world-fixed loads.
      if (Gj.squaredNorm() > 0.0)
        for (int k = j; k >= 0; k = model.parent(k)) {
          const Link& Lk = model.link(k);
          for (int c = Lk.idx_v; c < Lk.idx_v + Lk.nv; ++c)
            out(r, c) += sr.dot(ForceCross(s(c), Gj));
        }
      // Joints below j: the link-fixed loads turning with them.
      for (int k = j + 1; k < n; ++k) {
        const Vector6& Bk = B[static_cast<std::size_t>(k)];
        if (Bk.squaredNorm() == 0.0 || model.link(k).nv == 0) continue;
        int a = model.parent(k);
        while (a > j) a = model.parent(a);
        if (a != j) continue;  // not in j's subtree
        const Link& Lk = model.link(k);
        for (int c = Lk.idx_v; c < Lk.idx_v + Lk.nv; ++c) out(r, c) -= sr.dot(ForceCross(s(c), Bk));
      }
    }
    // A coupled joint's own subspace K(q): -(dK_r/dq_c)^T E_j in the link frame.
    if (model.joint_type(j) == JointType::kCoupled && Ej.squaredNorm() > 0.0) {
      const CoupledJointMotion& m =
          data.coupled[static_cast<std::size_t>(data.coupled_index[static_cast<std::size_t>(j)])];
      const Vector6 Ej_link = data.pose[j].ActInverseForce(Ej);
      for (int c = 0; c < Lj.nv; ++c)
        for (int r = 0; r < Lj.nv; ++r)
          out(Lj.idx_v + r, Lj.idx_v + c) -= m.dK[static_cast<std::size_t>(c)].col(r).dot(Ej_link);
    }
  }
  if (!map) return;
  // Coordinates: the columns of a spherical or free joint times dtheta/dq.
  for (const int k : data.mapped_links) {
    const Link& Lk = model.link(k);
    const MatrixX block = scratch.middleCols(Lk.idx_v, Lk.nv) *
                          data.Q[static_cast<std::size_t>(k)].topLeftCorner(Lk.nv, Lk.nv);
    scratch.middleCols(Lk.idx_v, Lk.nv) = block;
  }
  dtau_dq += scratch;
}

}  // namespace motid
