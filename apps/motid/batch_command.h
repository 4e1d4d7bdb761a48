// `motid batch MANIFEST.yaml [--scheduler ADDRESS] [--workers N] [--out DIR] [--force]`: many
// trials at once on Dask distributed, run by the Python package's batch runner
// (python/motid/batch.py, docs/batch.md), which this subcommand starts with the interpreter and the
// package motid was built with.
#pragma once

#include "common.h"

namespace motid::app {

/// Registry entry point: declares the options of `motid batch` on `command`.
SubcommandAction AddBatchCommand(CLI::App* command);

}  // namespace motid::app
