// One Jacobian of a state as a labelled table (what `motid jacobian` prints): the matrix with a
// name per row and column, and its CSV and JSON texts.
#pragma once

#include <string>
#include <vector>

#include "motid/cmtm/jacobians.h"
#include "motid/model/model.h"

namespace motid {

/// Which Jacobian JacobianTableAt() computes.
enum class JacobianOf {
  kTorque,      ///< nv x 3nv, GetTorqueJacobian()
  kTorqueRow,   ///< the rows of one joint, GetTorqueJacobianRows()
  kLinkMotion,  ///< 18 x 3nv, GetLinkMotionJacobian()
  kLinkForce,   ///< 6 x 3nv, GetLinkForceJacobian()
  kJointForce,  ///< 6 x 3nv, GetJointForceJacobian()
};

/// A Jacobian with its row and column names.
struct JacobianTable {
  MatrixX matrix;
  /// tau:<coordinate> for torques; dalpha.*, dv.*, dvdot.* (vx .. wz) for link motion; df.* or
  /// df_joint.* for forces.
  std::vector<std::string> rows;
  /// 3nv: q:<coordinate>, qd:..., qdd:... (or theta, psi, psidot with tangent variables).
  std::vector<std::string> columns;
};

/// The Jacobian `of` (of link `link` for all but kTorque) at (q, qd, qdd), nv each, with respect
/// to `vars`. Throws ComputationError when it has non-finite entries.
JacobianTable JacobianTableAt(const Model& model, const VectorX& q, const VectorX& qd,
                              const VectorX& qdd, JacobianOf of, int link, JacobianVariables vars);

/// CSV: a header "row,<columns>", then one line per row, numbers as FormatShortest().
std::string JacobianCsv(const JacobianTable& table);

/// JSON: {"model", "nv", "variables", "rows", "columns", "matrix" (rows of numbers)}.
std::string JacobianJson(const JacobianTable& table, const std::string& model_name, int nv,
                         JacobianVariables vars);

}  // namespace motid
