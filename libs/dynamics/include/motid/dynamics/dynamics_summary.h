// The summary of a trial's inverse dynamics, the summary.json of `motid dynamics`, written by the
// command and by the Python binding alike.
#pragma once

#include "motid/core/json_writer.h"
#include "motid/dynamics/run_dynamics.h"

namespace motid {

/// Writes the summary of `report` for `request` (the inputs, the plates' bodies, the cut-off, the
/// frames and time range, the root residuals' RMS and peaks, the coordinates the table lacked and
/// the speed over `wall_time_s`) as the members of the JSON object that `json` has open.
void WriteDynamicsSummary(const DynamicsRequest& request, const DynamicsReport& report,
                          double wall_time_s, JsonWriter* json);

}  // namespace motid
