// The tables of `motid dynamics`: the generalized forces, joint powers and root residuals as
// OpenSim storage files (the JSON summary is dynamics_summary.h).
#pragma once

#include <filesystem>

#include "motid/dynamics/residual_reduction.h"
#include "motid/dynamics/run_dynamics.h"

namespace motid {

/// Writes inverse_dynamics.sto, joint_powers.sto and residuals.sto of `result` into `dir`
/// (atomically).
void WriteDynamicsTables(const std::filesystem::path& dir, const TrialDynamicsResult& result);

/// Writes residuals_reduced.sto (the root residuals after the reduction) and
/// coordinates_reduced.sto (the corrected coordinates) into `dir` (atomically).
void WriteResidualReductionTables(const std::filesystem::path& dir,
                                  const TrialDynamicsResult& result,
                                  const ResidualReductionResult& reduction);

}  // namespace motid
