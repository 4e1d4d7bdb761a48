// Reading the logs of one run for identification (docs/identification.md): one CSV file with
// time, q:<joint>, qd:<joint> (optional) and tau:<joint> columns, or one file per quantity (a table
// with one column per joint, or one number per line, sample-major).
#pragma once

#include <filesystem>

#include "motid/ident/identify_from_logs.h"
#include "motid/model/model.h"

namespace motid {

/// Where the samples of one run come from.
struct JointLogFiles {
  enum class Layout {
    kCsv,      ///< one CSV file: time, q:<joint>, qd:<joint> (optional), tau:<joint> columns
    kTables,   ///< one file per quantity, one column per joint, optional header row
    kStacked,  ///< one file per quantity, one number per line, sample-major (nv per sample)
  };
  Layout layout = Layout::kCsv;
  std::filesystem::path csv, q, qd, tau, time;  ///< empty: absent
  double rate_hz = 0.0;                         ///< sampling rate when there is no time
};

/// The samples of `files` for the coordinates of `model` (CoordinateNames()). Throws motid::Error
/// naming the file, line and column of a missing, unknown or non-finite value, or of files of
/// different lengths.
JointLogs ReadJointLogs(const JointLogFiles& files, const Model& model);

}  // namespace motid
