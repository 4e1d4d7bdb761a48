// The summary of an identification from logs, the report.json of `motid identify`, written by the
// command and by the Python binding alike.
#pragma once

#include <string>

#include "motid/core/json_writer.h"
#include "motid/ident/identify_from_logs.h"
#include "motid/model/model.h"

namespace motid {

/// Writes the summary of `result` (the model read from `model_path`, its joints, the method,
/// sample counts, condition number, residuals per joint on the training and validation data, the
/// physically consistent estimate, the base parameters with their standard deviations and the
/// warnings) as the members of the JSON object that `json` has open.
void WriteIdentifySummary(const Model& model, const std::string& model_path,
                          const IdentifyFromLogsOptions& options,
                          const IdentifyFromLogsResult& result, JsonWriter* json);

}  // namespace motid
