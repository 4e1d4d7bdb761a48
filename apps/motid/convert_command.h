// `motid convert IN OUT`: marker and trajectory files from one format to another, by extension.
#pragma once

#include "common.h"

namespace motid::app {

/// Registry entry point: declares the options of `motid convert` on `command`.
SubcommandAction AddConvertCommand(CLI::App* command);

}  // namespace motid::app
