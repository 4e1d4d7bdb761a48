// OpenSim .mot and .sto tables (joint angles, analog channels, any time series).
//
// Layout:
//   <table name>            optional first line without '='
//   version=1               key=value lines; nRows, nColumns (counting the time column) and
//   nRows=73                inDegrees=yes|no are checked and interpreted, the others are kept
//   nColumns=24             as metadata; a free text line naming the angle unit in words
//   inDegrees=yes           ("Angles are in degrees.", as OpenSim writes without inDegrees) sets
//   endheader               the unit when no inDegrees line does; other free text is ignored
//   time  <label> ...       column labels, tab-separated
//   0.40  4.84 ...          rows of numbers separated by tabs or blanks; NaN = missing
#pragma once

#include <filesystem>
#include <istream>
#include <ostream>
#include <string_view>

#include "motid/io/time_table.h"

namespace motid {

/// Reads a .mot or .sto file. Values are as stored; in_degrees tells the unit of angles: yes or
/// no from an inDegrees line or the header's words, unknown (with the reason) otherwise.
/// @throws motid::Error naming the file, line and field at fault (no endheader, counts that
/// disagree with the data, an inDegrees line that the header's words contradict, non-numeric
/// cells, rows of the wrong length, time running backwards).
TimeTable ReadOpenSimTable(const std::filesystem::path& path);

/// As above, from a stream; `name` is used in error messages.
TimeTable ReadOpenSimTable(std::istream& in, std::string_view name);

/// Choices for WriteOpenSimTable().
struct OpenSimTableWriteOptions {
  /// Digits of each number; 0 writes the shortest text that reads back to the same double.
  int significant_digits = 0;
};

/// Writes `table` as .mot/.sto (the format is the same), atomically: the name line (table.name,
/// or the file stem when empty), version (from metadata, default 1), nRows, nColumns,
/// inDegrees (only when known), the remaining metadata, endheader, the labels and the rows.
/// @throws motid::Error on inconsistent sizes, labels holding tabs or line breaks, or I/O failure.
void WriteOpenSimTable(const std::filesystem::path& path, const TimeTable& table,
                       const OpenSimTableWriteOptions& options = {});

/// As above, to a stream; `default_name` is used when table.name is empty.
void WriteOpenSimTable(std::ostream& out, const TimeTable& table, std::string_view default_name,
                       const OpenSimTableWriteOptions& options = {});

}  // namespace motid
