// The summary of an excitation design, the report of `motid excite`, written by the command and
// by the Python binding alike.
#pragma once

#include "motid/core/json_writer.h"
#include "motid/excite/design_excitation.h"
#include "motid/model/model.h"

namespace motid {

/// Writes the summary of `result` (the model, trajectory and criterion kinds, the designed and
/// baseline criterion values, condition numbers and limit margins, times, the gradient check, each
/// start and each limit term) as the members of the JSON object that `json` has open.
void WriteExciteSummary(const Model& model, const DesignExcitationOptions& options,
                        const DesignExcitationResult& result, JsonWriter* json);

}  // namespace motid
