// CSV tables with a header row: joint trajectories and other time series.
//
// Layout:
//   # inDegrees=yes          optional comment lines starting with '#'; "# key=value" lines are
//   # source=walk1           kept as metadata, inDegrees=yes|no sets TimeTable::in_degrees
//   time,q0,q1,...           (unknown without it); header row: the first column is time [s],
//                            non-decreasing
//   0.0,0.1,0.2,...          rows; empty cells and NaN are missing values
// Cells may be quoted with '"' ("" inside quotes is one quote); blanks around cells are ignored.
#pragma once

#include <filesystem>
#include <istream>
#include <ostream>
#include <string_view>

#include "motid/io/time_table.h"

namespace motid {

/// Choices for reading and writing CSV.
struct CsvOptions {
  char delimiter = ',';  ///< ',' ';' '\t' or '|'
  /// Writing: precede the header row by "# inDegrees=..." (when in_degrees is known) and the
  /// metadata as comment lines.
  /// Off by default, since not every CSV consumer skips comments.
  bool write_comments = false;
  /// Writing: digits of each number; 0 writes the shortest text that reads back exactly.
  int significant_digits = 0;
  /// Reading: reject a table whose first label does not name a time column (IsTimeLabel), with
  /// a message that counts all the columns. Off by default: any first column is read as time.
  bool require_time_column = false;
};

/// True for labels that name a time column: "time", "t", "times", "Frame#", or "time" followed
/// by a non-letter ("time_s", "Time [s]"), in any case.
bool IsTimeLabel(std::string_view label);

/// Reads a CSV table whose first column is time.
/// @throws motid::Error naming the file, line and column at fault.
TimeTable ReadCsv(const std::filesystem::path& path, const CsvOptions& options = {});

/// As above, from a stream; `name` is used in error messages.
TimeTable ReadCsv(std::istream& in, std::string_view name, const CsvOptions& options = {});

/// Writes `table` as CSV, atomically.
/// @throws motid::Error on inconsistent sizes, unwritable labels or I/O failure.
void WriteCsv(const std::filesystem::path& path, const TimeTable& table,
              const CsvOptions& options = {});

/// As above, to a stream.
void WriteCsv(std::ostream& out, const TimeTable& table, const CsvOptions& options = {});

}  // namespace motid
