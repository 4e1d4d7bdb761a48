// `motid render`: a model at a configuration, or along a trajectory, with its markers and measured
// markers, from a chosen camera, to a PNG picture or a video (docs/apps.md).
#pragma once

#include "common.h"

namespace motid::app {

/// Registry entry point: declares the options of `motid render` on `command`.
SubcommandAction AddRenderCommand(CLI::App* command);

}  // namespace motid::app
