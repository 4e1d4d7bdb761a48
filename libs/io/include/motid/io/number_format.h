// Numbers for people: a fixed number of significant digits and aligned tables with units, for
// summaries and tables printed by the commands. Data files use the shortest round-trip text
// instead (the CSV, .mot/.sto and trajectory writers).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "motid/spatial/types.h"

namespace motid {

/// `x` rounded to `digits` significant digits (1 to 17), without trailing zeros: plain decimal
/// notation for 1e-4 <= |x| < 10^digits ("0.0001235", "63.96", "1235"), else scientific
/// ("1.235e+09", "-2.5e-07"). "0", "NaN", "inf" and "-inf" as such.
/// @throws motid::Error if digits is outside [1, 17].
std::string FormatDigits(double x, int digits);

/// FormatDigits(x, digits) followed by a blank and `unit` (nothing when `unit` is empty).
std::string FormatQuantity(double x, int digits, std::string_view unit);

/// One numeric column of a table.
struct TableColumn {
  std::string header;  ///< e.g. "condition number"
  std::string unit;    ///< e.g. "kg m^2"; shown as "header [unit]"; empty for pure numbers
  int digits = 4;      ///< significant digits of every value
};

/// A text table: a header line, then one line per row; the first column holds `row_labels`
/// under `label_header` (left-aligned), the others the values of `columns` (right-aligned,
/// FormatDigits). Columns are separated by two blanks; every line ends in '\n'.
/// @throws motid::Error if values is not row_labels.size() x columns.size() or a column's digits
/// are outside [1, 17].
std::string FormatTable(std::string_view label_header, const std::vector<std::string>& row_labels,
                        const std::vector<TableColumn>& columns, const MatrixX& values);

}  // namespace motid
