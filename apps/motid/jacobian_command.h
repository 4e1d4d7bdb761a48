// `motid jacobian`: an analytical Jacobian (paper Sec. IV) of a model at one state, as CSV or JSON.
#pragma once

#include <string>

#include "common.h"

namespace motid::app {

/// Registry entry point: declares the options of `motid jacobian` on `command`.
SubcommandAction AddJacobianCommand(CLI::App* command);

}  // namespace motid::app
