// The workspace of the CMTM algorithms: allocated once per Model, reused for every call.
#pragma once

#include <cstdint>
#include <vector>

#include "motid/model/joint.h"
#include "motid/model/model.h"
#include "motid/spatial/cmtm.h"
#include "motid/spatial/inertia.h"
#include "motid/spatial/types.h"

namespace motid {

/// Per-link kinematic and dynamic quantities of one state, all in link frames (paper Eqs. 5, 7).
/// One Data per thread; a Model may be shared. Constructing it allocates; the algorithms do not.
class Data {
 public:
  explicit Data(const Model& model);

  int num_links() const { return static_cast<int>(pose.size()); }
  /// The id of the Model this Data was made for (Model::id()).
  std::uint64_t model_id() const { return model_id_; }
  /// True if this Data was made for `model` (or a copy of it).
  bool IsFor(const Model& model) const { return model_id_ == model.id(); }

  // ---- kinematics (ComputeForwardKinematics, ComputeInverseDynamics) ----
  std::vector<Transform> pose;      ///< A_i: link frame in the world
  std::vector<Transform> pose_rel;  ///< A_i^{p(i)}: link frame in the parent frame
  std::vector<Vector6> v;           ///< v_i: body twist [v; omega] of link i (Eq. 7)
  std::vector<Vector6> vdot;        ///< vdot_i: its time derivative; after inverse dynamics it is
                                    ///< taken relative to free fall (gravity as base acceleration)
  std::vector<Vector6> v_rel;       ///< v_i^{p(i)} = K_i psi_i (Eq. 37)
  std::vector<Vector6> vdot_rel;    ///< vdot_i^{p(i)} = K_i psidot_i
  VectorX psi;                      ///< joint velocity variables psi (nv)
  VectorX psidot;                   ///< their derivatives (nv)
  bool gravity_in_vdot = false;     ///< whether vdot holds the gravity offset of inverse dynamics

  // ---- dynamics (ComputeInverseDynamics) ----
  std::vector<Vector6> f;        ///< f_i: inertial force of link i (Eq. 13), link frame
  std::vector<Vector6> f_joint;  ///< f_i^{p(i)}: constraint force of joint i (Eq. 38), link frame
  VectorX tau;                   ///< joint torques tau (Eq. 39), nv; for a free joint the
                                 ///< 6-D wrench needed from outside, in the link frame

  // ---- Jacobian terms (ComputeJacobianTerms), all in the world frame ----
  bool terms_with_dynamics = false;  ///< kDynamics terms (forces available)
  std::vector<Vector6> V;            ///< A_i v_i
  std::vector<Vector6> W;            ///< A_i vdot_i
  /// Per coordinate c of link k = link_of_coordinate(c): rows 0-5 of SY hold S = A_k K_k, rows
  /// 6-11 Y = [(V_p + V_k).] S; rows 0-5 of TU hold T = [V_p.] S, rows 6-11
  /// U = [W_p.] S + [V_p.] T (p the parent of k; V, W of the world are 0 and the base
  /// acceleration). 12 x nv each.
  MatrixX SY, TU;
  /// S^T, nv x 6 (row c = S of coordinate c), for products that run over coordinates.
  MatrixX ST;
  std::vector<SpatialInertia> M_world;   ///< single link inertia A^-T M A^-1
  std::vector<SpatialInertia> Mc_world;  ///< composite inertia Mhat (Eq. 97), world frame
  /// P = Dhat - Mhat [V.] in the world frame (Dhat of Eq. 98), held as P = Mcdot - [hc.^]:
  /// Mcdot the rate of change of Mc (a zero-mass inertia, see InertiaRate) and hc the composite
  /// momentum, because P_j sums a per-link term over the subtree.
  std::vector<SpatialInertia> Mcdot_world;
  std::vector<Vector6> hc_world;
  std::vector<Vector6> f_joint_world;  ///< A_i^-T f_i^{p(i)}
  /// Torque-row factors, nv x 12: row c = [b_c a_c] with a = S^T Mhat, b = S^T (Dhat - Mhat [V.]).
  MatrixX BA;
  /// Constraint-force columns of each coordinate for its ancestors' rows (Eq. 78, k in C(j)),
  /// world frame, 6 x 3nv in the [theta | psi | psidot] layout.
  MatrixX F;
  std::vector<Eigen::Matrix<double, 12, 1>> subtree_ba;  ///< scratch of the transpose product
  std::vector<Vector6> path_s;                           ///< scratch of the transpose product
  std::vector<CoordinateMap> Q;                          ///< joint maps (spherical and free joints)
  std::vector<int> mapped_links;  ///< links whose joint map is not the identity (spherical, free)
  MatrixX map_scratch;            ///< the columns of one mapped joint, max(18, nv) x 18 (scratch)

  // ---- coupled joints (CoupledJoint, docs/design/coupled_joint.md) ----
  std::vector<int> coupled_index;  ///< per link: its entry in `coupled`, -1 for other joints
  std::vector<int> coupled_links;  ///< the links with a coupled joint
  /// K(q), v_rel, vdot_rel and their derivatives at the state of the last pass, link frame.
  std::vector<CoupledJointMotion> coupled;
  /// n x n (top-left): entry (r, m) = f_joint^T dK_r/dq_m, the part of dtau_r/dq_m from the
  /// variation of K(q) itself (kDynamics terms).
  std::vector<Matrix6> coupled_dtau_dq;

  // ---- CMTM chain product (ComputeForwardKinematicsByCmtm) ----
  std::vector<Cmtm> X;      ///< X_i (Eq. 40)
  std::vector<Cmtm> X_rel;  ///< X_i^{p(i)}

 private:
  std::uint64_t model_id_ = 0;
};

namespace internal {
[[noreturn]] void AbortOnDataOfAnotherModel(const Model& model, const Data& data);
}  // namespace internal

/// Where an algorithm starts: aborts with a message if `data` was made for another Model. One
/// comparison, always on: a Data of another Model (or of a Model rebuilt at the same address)
/// would otherwise be read out of bounds or silently give another model's results.
inline void CheckDataIsFor(const Model& model, const Data& data) {
  if (!data.IsFor(model)) [[unlikely]]
    internal::AbortOnDataOfAnotherModel(model, data);
}

}  // namespace motid
