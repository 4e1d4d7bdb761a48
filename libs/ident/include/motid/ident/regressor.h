// The inertial-parameter regressor: joint torques are linear in the 10 standard inertial
// parameters of every link and in the per-joint friction and rotor-inertia terms,
// tau = Y(q, qd, qdd) phi (docs/identification.md).
//
// Parameter order per link (columns 10 i .. 10 i + 9 for link i, link frame, about the link
// frame origin):  [m, mcx, mcy, mcz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]
// with m [kg], m c = h the first moment [kg m] and Io the inertia about the origin [kg m^2].
// Then, for every 1-DOF (revolute or prismatic) joint in link order, the enabled joint terms in
// the order [fv, fc, fo, Ia]: viscous friction fv qd, Coulomb friction fc tanh(qd / eps) (a smooth
// sign), a constant offset fo and the rotor (reflected motor) inertia Ia qdd.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "motid/cmtm/data.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace motid {

/// Number of standard inertial parameters per link.
inline constexpr int kParametersPerLink = 10;

/// Which joint terms the regressor has besides the inertial parameters.
struct RegressorOptions {
  bool viscous_friction = false;  ///< fv qd
  bool coulomb_friction = false;  ///< fc tanh(qd / coulomb_velocity)
  bool friction_offset = false;   ///< fo
  bool rotor_inertia = false;     ///< Ia qdd
  /// Velocity scale eps of the smooth sign tanh(qd / eps) [rad/s or m/s], > 0.
  double coulomb_velocity = 0.01;

  /// Number of enabled terms per 1-DOF joint (0..4).
  int terms_per_joint() const {
    return int{viscous_friction} + int{coulomb_friction} + int{friction_offset} +
           int{rotor_inertia};
  }
  /// False, with the reason in `why` (if not null), for a non-positive or non-finite
  /// coulomb_velocity.
  bool IsValid(std::string* why) const;
};

/// Kind of a joint-term column.
enum class JointTermKind { kViscous, kCoulomb, kOffset, kRotorInertia };

/// One joint-term column: its kind and the coordinate index (into q, qd, qdd, tau) it acts on.
struct JointTerm {
  JointTermKind kind;
  int coordinate;
};

/// The joint-term columns of `model` for `options`, in column order (after the 10 N inertial ones).
std::vector<JointTerm> JointTerms(const Model& model, const RegressorOptions& options);

/// Number of regressor columns: 10 num_links + the joint terms.
int NumRegressorColumns(const Model& model, const RegressorOptions& options);

/// Column names: "<link>.m", "<link>.mcx", ..., "<link>.Izz", then "<joint>.fv", "<joint>.fc",
/// "<joint>.fo", "<joint>.Ia".
std::vector<std::string> RegressorColumnNames(const Model& model, const RegressorOptions& options);

/// The standard parameters phi of the model's own inertias (10 per link) followed by `joint_terms`
/// (zeros if empty; otherwise it must have the number of joint-term columns).
VectorX StandardParameters(const Model& model, const RegressorOptions& options,
                           const VectorX& joint_terms = {});

/// The 10 standard parameters of one spatial inertia, in the order above.
Eigen::Matrix<double, 10, 1> InertiaToParameters(const SpatialInertia& inertia);
/// The spatial inertia of 10 standard parameters (no physical check: any vector is accepted).
SpatialInertia ParametersToInertia(const Eigen::Ref<const Eigen::Matrix<double, 10, 1>>& phi);

/// A copy of `model` whose link inertias are the first 10 num_links entries of `phi` (joint
/// terms, if present, are ignored). ModelBuilder checks each inertia: a link with positive mass
/// must have a positive semi-definite spatial inertia (massless "unit" parameter vectors pass).
Model ModelWithParameters(const Model& model, const Eigen::Ref<const VectorX>& phi);

/// Workspace of ComputeRegressor: allocated once per (Model, RegressorOptions), reused per sample.
class RegressorData {
 public:
  RegressorData(const Model& model, const RegressorOptions& options);

  const RegressorOptions& options() const { return options_; }
  int num_columns() const { return static_cast<int>(Y.cols()); }

  Data kinematics;  ///< forward kinematics of the last sample (true accelerations)
  /// Per link: the body acceleration with gravity as base acceleration, vdot_i + [R_i^T (-g); 0].
  std::vector<Vector6> a;
  /// Per link: the 6 x 10 map from the link's parameters to its inertial force f_i (Eq. 13),
  /// mapped to the world frame (A_i^-T f_i, moment about the world origin).
  std::vector<Eigen::Matrix<double, 6, 10>> link_block;
  /// Per link: the world motion axis [p x a; a] (revolute) or [a; 0] (prismatic) of its joint.
  std::vector<Vector6> joint_axis_world;
  std::vector<JointTerm> joint_terms;
  MatrixX Y;  ///< nv x num_columns, the regressor of the last sample

 private:
  RegressorOptions options_;
};

/// The regressor Y (nv x NumRegressorColumns) with tau = Y phi for the inverse dynamics of
/// ComputeInverseDynamics (gravity included; a free root joint's rows are the 6-D wrench needed
/// from outside, in the root link frame). Body-frame velocities and accelerations give each link's
/// 6 x 10 block; each block is then carried to the root through the ancestors (the backward pass
/// of Eq. 38), filling the rows of every joint it loads. Does not allocate.
/// @return data->Y
const MatrixX& ComputeRegressor(const Model& model, const Eigen::Ref<const VectorX>& q,
                                const Eigen::Ref<const VectorX>& qd,
                                const Eigen::Ref<const VectorX>& qdd, RegressorData* data);

}  // namespace motid
