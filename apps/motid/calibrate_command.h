// `motid calibrate`: a subject-specific skeleton (segment scales, joint and marker offsets) and
// joint angles from a static trial and a motion trial of marker data (docs/calibration.md).
#pragma once

#include "common.h"

namespace motid::app {

/// Registry entry point: declares the options of `motid calibrate` on `command`.
SubcommandAction AddCalibrateCommand(CLI::App* command);

}  // namespace motid::app
