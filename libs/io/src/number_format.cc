#include "motid/io/number_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "motid/core/error.h"

namespace motid {
namespace {

void StripZeros(std::string* s) {
  if (s->find('.') == std::string::npos) return;
  while (s->back() == '0') s->pop_back();
  if (s->back() == '.') s->pop_back();
}

}  // namespace

std::string FormatDigits(double x, int digits) {
  if (digits < 1 || digits > 17)
    throw Error("FormatDigits: digits must be in [1, 17], got " + std::to_string(digits));
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (x == 0.0) return "0";
  // The rounded value's exponent, from the scientific form (rounding may carry: 9.9996 -> 10.00).
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*e", digits - 1, x);
  const char* e = std::strchr(buf, 'e');
  const int exponent = std::atoi(e + 1);
  if (exponent >= -4 && exponent < digits) {
    std::snprintf(buf, sizeof(buf), "%.*f", std::max(0, digits - 1 - exponent), x);
    std::string s = buf;
    StripZeros(&s);
    return s == "-0" ? "0" : s;
  }
  std::string mantissa(buf, static_cast<std::size_t>(e - buf));
  StripZeros(&mantissa);
  return mantissa + e;
}

std::string FormatQuantity(double x, int digits, std::string_view unit) {
  std::string s = FormatDigits(x, digits);
  if (!unit.empty()) {
    s += ' ';
    s += unit;
  }
  return s;
}

std::string FormatTable(std::string_view label_header, const std::vector<std::string>& row_labels,
                        const std::vector<TableColumn>& columns, const MatrixX& values) {
  if (values.rows() != static_cast<Eigen::Index>(row_labels.size()) ||
      values.cols() != static_cast<Eigen::Index>(columns.size()))
    throw Error("FormatTable: values are " + std::to_string(values.rows()) + " x " +
                std::to_string(values.cols()) + " for " + std::to_string(row_labels.size()) +
                " rows and " + std::to_string(columns.size()) + " columns");
  const std::size_t nc = columns.size() + 1;
  std::vector<std::vector<std::string>> cells(row_labels.size() + 1, std::vector<std::string>(nc));
  cells[0][0] = label_header;
  for (std::size_t c = 0; c < columns.size(); ++c)
    cells[0][c + 1] = columns[c].unit.empty() ? columns[c].header
                                              : columns[c].header + " [" + columns[c].unit + "]";
  for (std::size_t r = 0; r < row_labels.size(); ++r) {
    cells[r + 1][0] = row_labels[r];
    for (std::size_t c = 0; c < columns.size(); ++c)
      cells[r + 1][c + 1] = FormatDigits(
          values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)), columns[c].digits);
  }
  std::vector<std::size_t> width(nc, 0);
  for (const auto& row : cells)
    for (std::size_t c = 0; c < nc; ++c) width[c] = std::max(width[c], row[c].size());
  std::string out;
  for (const auto& row : cells) {
    std::string line;
    for (std::size_t c = 0; c < nc; ++c) {
      const std::string pad(width[c] - row[c].size(), ' ');
      if (c > 0) line += "  ";
      line += c == 0 ? row[c] + pad : pad + row[c];
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

}  // namespace motid
