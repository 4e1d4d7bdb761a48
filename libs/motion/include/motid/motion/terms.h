// Costs and constraints of a trajectory optimization on a time grid (paper Sec. II, Eq. 1): each
// term is a function of one physical quantity y_ij of the model at one or all samples.
#pragma once

#include <string>

#include "motid/spatial/types.h"

namespace motid {

/// A point fixed on a link: `offset` [m] in the link frame.
struct LinkPoint {
  int link = -1;
  Vector3 offset = Vector3::Zero();
};

/// The physical quantities y that a term can constrain or penalise.
enum class Quantity {
  kJointPosition,            ///< q_c of coordinate `coordinate` (1)
  kJointVelocity,            ///< qd_c (1)
  kJointAcceleration,        ///< qdd_c (1)
  kJointTorque,              ///< tau_c (1), with gravity
  kJointForce,               ///< constraint force f_j^{p(j)} of link `point.link`, link frame (6)
  kPointPosition,            ///< world position of `point` (3) [m]
  kPointVelocity,            ///< world velocity of `point` (3) [m/s]
  kPointAcceleration,        ///< world acceleration of `point` (3) [m/s^2], gravity excluded
  kLinkOrientation,          ///< rotation vector of R_target^T R_link (3) [rad]
  kLinkAngularVelocity,      ///< world angular velocity of `point.link` (3) [rad/s]
  kLinkAngularAcceleration,  ///< world angular acceleration of `point.link` (3) [rad/s^2]
  kPointDistance,            ///< |p(point) - p(other)| (1) [m]
};

/// Number of components of a quantity.
int QuantitySize(Quantity q);

/// What a term does with its quantity.
enum class TermKind {
  /// Cost weight * |y - target|^2 (at `time`), or weight * integral |y - target|^2 dt over the
  /// grid when `time` is negative.
  kTarget,
  /// Inequality lower <= y <= upper (componentwise; +-infinity disables a side) at `time`, or at
  /// every sample when `time` is negative; handled by a penalty in the solver.
  kBounds,
};

/// One cost or constraint of the problem.
struct Term {
  std::string name;
  Quantity quantity = Quantity::kPointPosition;
  TermKind kind = TermKind::kTarget;
  int coordinate = -1;  ///< for joint quantities
  LinkPoint point;      ///< for link quantities (and the first point of a distance)
  LinkPoint other;      ///< second point of kPointDistance
  VectorX target;       ///< kTarget: size QuantitySize (empty: zero)
  Matrix3 target_rotation = Matrix3::Identity();  ///< for kLinkOrientation
  VectorX lower, upper;                           ///< kBounds: size QuantitySize
  double weight = 1.0;
  double time = -1.0;  ///< [s]; negative: every sample
};

}  // namespace motid
