// The kinematics and dynamics of a model at one state (what `motid eval` reports): per link its
// world-frame motion and its link and joint forces, and the joint torques, as a table or JSON.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "motid/cmtm/kinematics.h"
#include "motid/core/json_writer.h"
#include "motid/model/model.h"

namespace motid {

/// Per-link results: world-frame motion, and the link and joint forces in the link frame.
struct LinkStateReport {
  WorldMotion world;
  Vector3 rotation_vector;  ///< log of world.rotation [rad]
  Vector6 force;            ///< f_i (Eq. 13), [force; moment]
  Vector6 joint_force;      ///< f_i^{p(i)} (Eq. 38), [force; moment]
};

/// The state (q, qd, qdd: nv each) and what EvaluateState() found there.
struct StateReport {
  VectorX q, qd, qdd;
  std::vector<LinkStateReport> links;  ///< num_links
  VectorX tau;                         ///< nv, gravity included
};

/// Forward kinematics and inverse dynamics at (q, qd, qdd). Throws ComputationError when a result
/// is not finite.
StateReport EvaluateState(const Model& model, const VectorX& q, const VectorX& qd,
                          const VectorX& qdd);

/// The report as a text table: per link its motion (world frame) and forces (link frame), then
/// the torques of every moving joint; 6 decimals.
void WriteStateTable(const Model& model, const StateReport& report, std::ostream& out);

/// The members "model" (with `model_spec`), "state", "frames", "links", "joints" and "tau" of
/// the report, into the open JSON object of `json`.
void WriteStateReportMembers(const Model& model, const std::string& model_spec,
                             const StateReport& report, JsonWriter* json);

}  // namespace motid
