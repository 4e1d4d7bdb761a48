// `motid optimize CONFIG.yaml --out DIR`: a trajectory optimization (paper Sec. II) set up in YAML
// (model, B-spline trajectory, time grid, costs and constraints, solver), solved by quasi-Newton
// with penalties and continuation; writes the trajectory, a JSON summary and pictures.
#pragma once

#include "common.h"

namespace motid::app {

/// Registry entry point: declares the options of `motid optimize` on `command`.
SubcommandAction AddOptimizeCommand(CLI::App* command);

}  // namespace motid::app
