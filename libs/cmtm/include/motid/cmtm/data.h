// The workspace of the CMTM algorithms: allocated once per Model, reused for every call.
#pragma once

#include <vector>

#include "motid/model/model.h"
#include "motid/spatial/cmtm.h"
#include "motid/spatial/types.h"

namespace motid {

/// Per-link kinematic and dynamic quantities of one state, all in link frames (paper Eqs. 5, 7).
/// One Data per thread; a Model may be shared. Constructing it allocates; the algorithms do not.
class Data {
 public:
  explicit Data(const Model& model);

  int num_links() const { return static_cast<int>(pose.size()); }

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

  // ---- CMTM chain product (ComputeForwardKinematicsByCmtm) ----
  std::vector<Cmtm> X;      ///< X_i (Eq. 40)
  std::vector<Cmtm> X_rel;  ///< X_i^{p(i)}
};

}  // namespace motid
