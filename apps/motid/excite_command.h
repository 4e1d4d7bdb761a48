// `motid excite CONFIG.yaml --out DIR`: an exciting trajectory for inertial identification
// (Fourier series or B-splines, at rest at both ends) that minimises a criterion of the stacked
// base regressor (condition number, log-determinant or a combination) within the robot's joint,
// torque, workspace and self-collision limits; writes the coefficients, a sampled CSV, report.json
// and plots (docs/excitation.md).
#pragma once

#include "common.h"

namespace motid::app {

/// Registry entry point: declares the options of `motid excite` on `command`.
SubcommandAction AddExciteCommand(CLI::App* command);

}  // namespace motid::app
