// Inverse dynamics by the body-frame Newton-Euler recursion (paper Eqs. 13, 38, 39).
#pragma once

#include <Eigen/Core>

#include "motid/cmtm/data.h"
#include "motid/model/model.h"

namespace motid {

/// Joint torques tau (nv) for coordinates q, qd, qdd. Gravity enters as the base acceleration
/// vdot_0 = [-g; 0] (docs/notation.md), so data->vdot and data->f hold "minus gravity" quantities.
/// Also fills the link forces f_i (Eq. 13) and the joint constraint forces f_i^{p(i)} (Eq. 38). A
/// free root joint's entry of tau is the 6-D wrench [force; moment] that the motion needs from
/// outside, in the root link frame. World poses (data->pose) are not updated.
/// @return data->tau
const VectorX& ComputeInverseDynamics(const Model& model, const Eigen::Ref<const VectorX>& q,
                                      const Eigen::Ref<const VectorX>& qd,
                                      const Eigen::Ref<const VectorX>& qdd, Data* data);

/// Kinetic energy sum_i 1/2 v_i^T M_i v_i after forward kinematics or inverse dynamics.
double ComputeKineticEnergy(const Model& model, const Data& data);

}  // namespace motid
