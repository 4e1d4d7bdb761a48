// The coefficients of a designed excitation trajectory as YAML, as `motid excite` writes them (the
// JSON summary of the design is excite_summary.h).
#pragma once

#include <string>

#include "motid/excite/design_excitation.h"
#include "motid/model/model.h"

namespace motid {

/// The trajectory `params` of `trajectory` (Fourier or B-spline) as YAML: joints, duration, kind,
/// its coefficients per joint and the parameters; `header` is its first comment line.
std::string ExcitationCoefficientsYaml(const Model& model, const std::string& header,
                                       double duration, const JointTrajectory& trajectory,
                                       const VectorX& params);

}  // namespace motid
