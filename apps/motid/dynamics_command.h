// `motid dynamics`: joint moments, powers and root residuals of a measured trial from a model,
// its coordinates and the trial's external loads (docs/dynamics.md, docs/apps.md).
#pragma once

#include "common.h"

namespace motid::app {

/// Registry entry point: declares the options of `motid dynamics` on `command`.
SubcommandAction AddDynamicsCommand(CLI::App* command);

}  // namespace motid::app
