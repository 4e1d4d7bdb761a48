// The report of an excitation design (what `motid excite` prints and writes): the JSON members of
// its summary and the coefficients of a designed trajectory as YAML.
#pragma once

#include <string>

#include "motid/core/json_writer.h"
#include "motid/excite/design_excitation.h"
#include "motid/model/model.h"

namespace motid {

/// The members of the design summary, from "trajectory" to "baseline" (sizes, criterion and
/// condition numbers of the design and its baseline, the gradient check, every start and every
/// limit margin), into the open JSON object of `json`.
void WriteExcitationReportMembers(const DesignExcitationOptions& options,
                                  const DesignExcitationResult& result, JsonWriter* json);

/// The trajectory `params` of `trajectory` (Fourier or B-spline) as YAML: joints, duration, kind,
/// its coefficients per joint and the parameters; `header` is its first comment line.
std::string ExcitationCoefficientsYaml(const Model& model, const std::string& header,
                                       double duration, const JointTrajectory& trajectory,
                                       const VectorX& params);

}  // namespace motid
