// The outputs of `motid dynamics` that are tables and numbers: the generalized forces, joint
// powers and root residuals as OpenSim storage files, and the members of the JSON summary.
#pragma once

#include <filesystem>

#include "motid/core/json_writer.h"
#include "motid/dynamics/run_dynamics.h"

namespace motid {

/// Writes inverse_dynamics.sto, joint_powers.sto and residuals.sto of `result` into `dir`
/// (atomically).
void WriteDynamicsTables(const std::filesystem::path& dir, const TrialDynamicsResult& result);

/// The members of the summary, from "model" to "frames_per_second" (inputs, frames, residual
/// RMS and peaks, missing coordinates, `wall_time_s`), into the open JSON object of `json`.
void WriteDynamicsSummaryMembers(const DynamicsRequest& request, const DynamicsReport& report,
                                 double wall_time_s, JsonWriter* json);

}  // namespace motid
