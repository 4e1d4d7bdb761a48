// motid identify: inertial-parameter identification from a logged run (docs/apps.md,
// docs/identification.md).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "common.h"
#include "motid/ident/identify_from_logs.h"
#include "motid/ident/joint_log_files.h"
#include "motid/ident/regressor.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace CLI {
class Option;
}  // namespace CLI

namespace motid::app {

/// Where the samples of one run come from.
using IdentifyData = JointLogFiles;

/// A validated `motid identify` request.
struct IdentifyRequest {
  std::string config_path;
  std::filesystem::path model_path;
  bool read_urdf_inertials = true;
  Model model;
  IdentifyData data;
  std::optional<IdentifyData> validation;
  double validation_fraction = 0.0;  ///< held-out tail of the run when there is no validation
  IdentifyTransmission transmission;
  IdentifyProcessing processing;
  RegressorOptions regressor;
  IdentifyMethod method = IdentifyMethod::kWls;
  double prior_weight = 1e-6;
  double condition_warning = 1000.0;
  std::string out_dir;  ///< empty: write no files
};

/// The options of IdentifyFromLogs that `request` gives (no progress callback).
IdentifyFromLogsOptions IdentifyOptions(const IdentifyRequest& request);

/// Reads the request's logs and identifies; progress lines go to `progress` (may be empty).
IdentifyFromLogsResult Identify(const IdentifyRequest& request,
                                const std::function<void(const std::string&)>& progress);

/// Runs the identification, prints the summary to `out` and, with an out_dir, writes
/// base_parameters.csv, standard_parameters.csv, identified.urdf, report.json and the torque
/// plots. Throws motid::Error for bad data (exit 2) and std::runtime_error when writing fails.
int RunIdentify(const IdentifyRequest& request, std::ostream& out);

/// The command line of `motid identify`.
struct IdentifyArgs {
  CommonOptions common;
  std::string method;
  CLI::Option* method_option = nullptr;  ///< --method, when given, overrides the config's method
};

/// Reads and checks the config named by `args` (motid::Error naming file, line and key path);
/// with an output folder, prepares it.
IdentifyRequest ReadIdentifyRequest(const IdentifyArgs& args);

/// Registry entry point: declares the options of `motid identify` on `command`.
SubcommandAction AddIdentifyCommand(CLI::App* command);

}  // namespace motid::app
