// Joint types, their motion subspaces K (paper Eq. 35) and the maps between joint coordinates
// (q, qd, qdd) and the tangent quantities (theta, psi, psidot) of Eqs. 36-37.
#pragma once

#include <string_view>
#include <variant>

#include <Eigen/Core>

#include "motid/model/coupled_joint.h"
#include "motid/spatial/transform.h"
#include "motid/spatial/types.h"

namespace motid {

struct FixedJoint {};
/// Rotation about a unit axis of the joint frame: R_J = exp(q [axis x]), K = [0; axis].
struct RevoluteJoint {
  Vector3 axis = Vector3::UnitZ();
};
/// Translation along a unit axis of the joint frame: p_J = q axis, K = [axis; 0].
struct PrismaticJoint {
  Vector3 axis = Vector3::UnitZ();
};
/// Ball joint with rotation-vector coordinates q (R_J = exp([q x])), K = [O3; E3].
struct SphericalJoint {};
/// Six-DOF joint with q = [translation t in the parent; rotation vector r], A_J = A(t, exp([r x])),
/// K = E6, so psi = [R^T tdot; J_r(r) rdot] is the body twist of the joint.
struct FreeJoint {};

// CoupledJoint (OpenSim's CustomJoint, motid/model/coupled_joint.h): K(q) depends on q; its
// coordinates are their own tangent variables (theta = q, psi = qd, psidot = qdd, Q = E), and the
// algorithms take K(q) and its derivatives from Data (docs/design/coupled_joint.md).

/// The closed set of joint types (STYLE: one visit per joint per pass).
using Joint = std::variant<FixedJoint, RevoluteJoint, PrismaticJoint, SphericalJoint, FreeJoint,
                           CoupledJoint>;

enum class JointType {
  kFixed = 0,
  kRevolute = 1,
  kPrismatic = 2,
  kSpherical = 3,
  kFree = 4,
  kCoupled = 5
};

inline JointType TypeOf(const Joint& j) { return static_cast<JointType>(j.index()); }
std::string_view JointTypeName(JointType type);

/// Number of coordinates (== number of velocity variables) of a joint: 0, 1, 1, 3, 6 or, for a
/// coupled joint, its num_coordinates.
int JointDof(const Joint& joint);

/// K of Eq. 35: 6 x n_j, constant in the joint (child) frame (for a coupled joint: K(0)).
using MotionSubspace = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
MotionSubspace JointMotionSubspace(const Joint& joint);

/// The joint's own motion A(0, R_J) (or A(p_J, E), A(t, R)) for coordinates q[0 .. dof).
Transform JointTransform(const Joint& joint, const double* q);

/// psi = dtheta/dt and psidot (Eq. 37) from q, qd, qdd, each of size dof.
void ComputeJointVelocity(const Joint& joint, const double* q, const double* qd, const double* qdd,
                          double* psi, double* psidot);

/// The 3n x 3n map Q with [dtheta; dpsi; dpsidot] = Q [dq; dqd; dqdd] (theta the tangent variation
/// of Eq. 36); the identity for 1-DOF joints, block lower-triangular for spherical and free joints.
using CoordinateMap = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 18, 18>;
void ComputeCoordinateMap(const Joint& joint, const double* q, const double* qd, const double* qdd,
                          CoordinateMap* Q);

}  // namespace motid
