// Analytical O(N) Jacobians of link motion, link force, joint constraint force and joint torque
// with respect to every joint's variables (paper Sec. IV, Eqs. 51-78, Appendices B and D).
//
// Column ordering of every Jacobian: [theta | psi | psidot] (tangent form, Eq. 49) or
// [q | qd | qdd] (coordinate form), each block nv wide in the model's coordinate order, so column
// c of block b belongs to coordinate c. Row ordering of a link-motion Jacobian: [dalpha; dv; dvdot]
// (Eq. 18), each 6 rows [linear; angular] in the link frame.
//
// The tangent form is exact for the paper's variations: dtheta is the body-frame perturbation of
// the joint (Eq. 36), dpsi, dpsidot those of the joint velocity variables (Eq. 37). The coordinate
// form chains them through the joint maps Q (for 1-DOF joints Q = E; spherical and free joints use
// rotation vectors: see motid/model/joint.h).
//
// Usage: ComputeJacobianTerms() once per state (O(N)), then any number of the Get* calls below.
#pragma once

#include <Eigen/Core>

#include "motid/cmtm/data.h"
#include "motid/model/model.h"

namespace motid {

/// The variables a Jacobian differentiates with respect to.
enum class JacobianVariables {
  kTangent,      ///< (theta, psi, psidot) of Eq. 49
  kCoordinates,  ///< (q, qd, qdd)
};

/// What the prepared terms describe.
enum class JacobianTermsKind {
  /// Kinematics with the world at rest (true link accelerations): link-motion Jacobians only.
  kKinematics,
  /// Inverse dynamics with gravity as base acceleration: every Jacobian, including forces and
  /// torques (link accelerations then carry the gravity offset, as in inverse dynamics).
  kDynamics,
};

/// The O(N) pass that every Jacobian below needs: kinematics (or inverse dynamics), world-frame
/// motion subspaces and their products with the link motion, the composite matrices Mhat (97) and
/// Dhat (98) of Appendix D in the world frame, and the joint maps Q. No heap allocation.
void ComputeJacobianTerms(const Model& model, const Eigen::Ref<const VectorX>& q,
                          const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd,
                          JacobianTermsKind kind, Data* data);

/// J_j of Eq. 51 for link `link`: 18 x 3nv, rows [dalpha; dv; dvdot] in the link frame.
void GetLinkMotionJacobian(const Model& model, const Data& data, int link, JacobianVariables vars,
                           Eigen::Ref<MatrixX> J);

/// L_j of Eqs. 60, 64 for link `link` (kDynamics terms): 6 x 3nv, the variation of the link's
/// inertial force f_j (Eq. 13, with gravity) in the link frame.
void GetLinkForceJacobian(const Model& model, const Data& data, int link, JacobianVariables vars,
                          Eigen::Ref<MatrixX> L);

/// N_j of Eqs. 66, 78 for the joint of link `link` (kDynamics terms): 6 x 3nv, the variation of
/// the joint constraint force f_j^{p(j)} in the link frame. O(N).
void GetJointForceJacobian(const Model& model, const Data& data, int link, JacobianVariables vars,
                           Eigen::Ref<MatrixX> N);

/// Rows of dtau/dx for the joint of link `link` (kDynamics terms): n_j x 3nv, K_j^T N_j. O(N).
void GetTorqueJacobianRows(const Model& model, const Data& data, int link, JacobianVariables vars,
                           Eigen::Ref<MatrixX> dtau_dx);

/// The full torque Jacobian dtau/dx (kDynamics terms): nv x 3nv. Equal to the stacked rows of
/// GetTorqueJacobianRows(), computed with blocked products over ancestors and descendants.
void GetTorqueJacobian(const Model& model, Data* data, JacobianVariables vars,
                       Eigen::Ref<MatrixX> dtau_dx);

/// The row vector g^T dtau/dx (kDynamics terms): out (3nv) for weights g (nv), in O(N) by a
/// subtree sum of the ancestor factors and a path sum of the descendant factors (Eq. 78), without
/// forming the Jacobian. This is the gradient of any scalar function c(tau) with g = dc/dtau.
void GetTorqueJacobianTransposeProduct(const Model& model, Data* data,
                                       const Eigen::Ref<const VectorX>& g, JacobianVariables vars,
                                       Eigen::Ref<VectorX> out);

/// The Jacobian block J_(j,k) = s_(j,k) Xhat_k^j G_k (Eq. 59) of link j with respect to joint k in
/// the paper's form, from the 6x6 blocks of Appendix B (Eqs. 84-89, with the corrected Eq. 87),
/// in link frames: 18 x 3n_k, columns [dtheta_k | dpsi_k | dpsidot_k]. Zero when k is not an
/// ancestor of j or j itself. For documentation and tests; the Get* functions use the
/// equivalent world-frame form.
MatrixX LinkMotionJacobianBlock(const Model& model, const Data& data, int j, int k);

}  // namespace motid
