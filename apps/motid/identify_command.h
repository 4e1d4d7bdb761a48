// motid identify: inertial-parameter identification from a logged run (docs/apps.md,
// docs/identification.md).
#pragma once

#include <filesystem>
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
  /// Transmission, processing, parameters, method, prior weight, condition warning and the
  /// held-out tail of the run when there is no validation (progress unset).
  IdentifyFromLogsOptions options;
  std::string out_dir;  ///< empty: write no files
};

/// Runs the identification, prints the summary to `out` and, with an out_dir, writes
/// base_parameters.csv, standard_parameters.csv, identified.urdf, report.json and the torque
/// plots. Throws motid::Error for bad data (exit 2) and std::runtime_error when writing fails.
int RunIdentify(const IdentifyRequest& request, std::ostream& out);

/// Registry entry point: declares the options of `motid identify` on `command`.
SubcommandAction AddIdentifyCommand(CLI::App* command);

}  // namespace motid::app
