// Assembling and checking TimeTable contents, shared by the .mot/.sto and CSV code.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "motid/io/time_table.h"

namespace motid::internal {

/// True for labels that name a time column: "time", "t", "times", "Frame#", or "time" followed
/// by a non-letter ("time_s", "Time [s]"), in any case.
bool IsTimeLabel(std::string_view label);

/// Collects the rows of a table from text cells, checking each cell.
class TableBuilder {
 public:
  explicit TableBuilder(std::string_view name) : name_(name) {}

  /// The label row: the first cell is the time column. Trailing empty cells are dropped.
  void SetLabels(std::vector<std::string_view> cells, long long line, TimeTable* table);
  /// One data row: time (finite, not before the previous row's) then one value per label; empty
  /// cells and NaN are missing.
  void AddRow(std::vector<std::string_view> cells, long long line);
  long long num_rows() const { return static_cast<long long>(times_.size()); }
  /// Moves the collected rows into `table`.
  void Finish(TimeTable* table);

 private:
  std::string name_;
  std::vector<std::string> labels_;  // including the time label
  std::vector<double> times_;
  long long last_line_ = 0;
  std::vector<double> values_;
};

/// Throws motid::Error (prefixed by `context`) if `table` cannot be written: sizes disagree,
/// a label is empty or holds one of `forbidden`, a value is infinite, or the number of
/// significant digits is outside [0, 17].
void CheckWritable(const TimeTable& table, std::string_view context, std::string_view forbidden,
                   int significant_digits);

/// Shortest round-trip text when `significant_digits` is 0, else that many digits.
std::string FormatNumber(double x, int significant_digits);

}  // namespace motid::internal
