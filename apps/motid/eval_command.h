// motid eval: kinematics and dynamics of a built-in model at one state (docs/apps.md).
#pragma once

#include <ostream>
#include <string>

#include "common.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace motid::app {

enum class EvalFormat { kTable, kJson };

/// A validated `motid eval` request: q, qd, qdd all of size model.nv().
struct EvalRequest {
  std::string model_spec;  ///< as given, e.g. "serial7"
  Model model;
  VectorX q, qd, qdd;
  EvalFormat format = EvalFormat::kTable;
  std::string out_dir;  ///< empty: write no files
};

/// Evaluates forward kinematics and inverse dynamics, prints the report to `out` in the requested
/// format and, with an out_dir, writes out_dir/eval.json. Throws std::runtime_error when the
/// computation or writing fails.
/// @return kExitSuccess
int RunEval(const EvalRequest& request, std::ostream& out);

/// Registry entry point: declares the options of `motid eval` on `command`.
SubcommandAction AddEvalCommand(CLI::App* command);

}  // namespace motid::app
