// The keys of `motid excite` (docs/excitation.md): the request read from the config and the
// command line.
#pragma once

#include <string>

#include "common.h"
#include "motid/excite/design_excitation.h"
#include "motid/model/model.h"

namespace motid::app {

struct ExciteArgs {
  CommonOptions common;
  // Command-line overrides of config keys, as given (empty: not given); the config layer checks
  // them as it checks the keys (Config::Override).
  std::string max_iterations;  ///< solver.max_iterations
  std::string starts;          ///< solver.starts
  std::string seed;            ///< solver.seed
  std::string threads;         ///< solver.threads
};

/// A validated `motid excite` request: the limits are the URDF's, then the config's, narrowed by
/// the position margin.
struct ExciteRequest {
  std::string config_path;
  std::string model_spec;
  Model model;
  double position_margin = 0.0;
  DesignExcitationOptions options;
  std::string out_dir;
};

/// Reads and checks the config named by `args` (motid::Error naming file, line and key path).
ExciteRequest ReadExciteRequest(const ExciteArgs& args);

}  // namespace motid::app
