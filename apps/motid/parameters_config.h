// The `parameters` section shared by `motid identify` and `motid excite`: which friction and
// rotor-inertia terms the regressor has.
#pragma once

#include <yaml-cpp/yaml.h>

#include "config.h"
#include "motid/ident/regressor.h"

namespace motid::app {

/// Reads `parameters: {friction: [viscous, coulomb, offset], rotor_inertia, coulomb_velocity}`
/// from `node` into `options`.
void ReadRegressorParameters(const Config& config, const YAML::Node& node,
                             RegressorOptions* options);

}  // namespace motid::app
