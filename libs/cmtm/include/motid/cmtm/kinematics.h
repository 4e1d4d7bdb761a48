// Forward kinematics with velocity and acceleration (paper Sec. III-D).
#pragma once

#include <Eigen/Core>

#include "motid/cmtm/data.h"
#include "motid/model/model.h"

namespace motid {

/// Link poses A_i for coordinates q (nv). Fills data->pose and data->pose_rel.
void ComputeForwardKinematics(const Model& model, const Eigen::Ref<const VectorX>& q, Data* data);

/// Link poses, body twists v_i and their derivatives vdot_i by the recursions of Eqs. 44, 46, 48,
/// with the world at rest (no gravity offset). Fills pose, pose_rel, v, vdot, v_rel, vdot_rel, psi,
/// psidot.
void ComputeForwardKinematics(const Model& model, const Eigen::Ref<const VectorX>& q,
                              const Eigen::Ref<const VectorX>& qd,
                              const Eigen::Ref<const VectorX>& qdd, Data* data);

/// The same quantities by the chain product of CMTMs X_i = X_{p(i)} X_i^{p(i)} (Eqs. 40-43),
/// multiplied block-wise; fills data->X and data->X_rel and extracts pose, v, vdot from them.
/// Slower than the recursion: it exists to demonstrate and test the CMTM identities.
void ComputeForwardKinematicsByCmtm(const Model& model, const Eigen::Ref<const VectorX>& q,
                                    const Eigen::Ref<const VectorX>& qd,
                                    const Eigen::Ref<const VectorX>& qdd, Data* data);

/// World-frame quantities of link i after forward kinematics: origin position, rotation, linear
/// velocity of the origin pdot = R v, angular velocity R omega, and the linear and angular
/// acceleration of the origin (pddot = R (vdot_lin + omega x v_lin), R omegadot).
struct WorldMotion {
  Vector3 position, linear_velocity, angular_velocity, linear_acceleration, angular_acceleration;
  Matrix3 rotation;
};
WorldMotion GetWorldMotion(const Data& data, int link);

}  // namespace motid
