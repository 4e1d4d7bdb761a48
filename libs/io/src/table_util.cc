#include "table_util.h"

#include <cctype>
#include <cmath>
#include <set>

#include "motid/core/error.h"
#include "text_util.h"

namespace motid::internal {

bool IsTimeLabel(std::string_view label) {
  const std::string l = ToLower(Trim(label));
  if (l == "t" || l == "time" || l == "frame#" || l == "times") return true;
  // "time_s", "time [s]", "time(s)", "Time (s)"
  return l.size() > 4 && l.compare(0, 4, "time") == 0 &&
         !std::isalpha(static_cast<unsigned char>(l[4]));
}

void TableBuilder::SetLabels(std::vector<std::string_view> cells, long long line,
                             TimeTable* table) {
  while (!cells.empty() && cells.back().empty()) cells.pop_back();
  if (cells.empty()) throw TextError(name_, line, "labels", "no column labels");
  std::set<std::string_view> seen;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].empty())
      throw TextError(name_, line, "labels", "column " + std::to_string(i + 1) + " has no label");
    if (!seen.insert(cells[i]).second)
      throw TextError(name_, line, cells[i], "column label given twice");
    labels_.emplace_back(cells[i]);
  }
  table->time_label = labels_[0];
  table->labels.assign(labels_.begin() + 1, labels_.end());
}

void TableBuilder::AddRow(std::vector<std::string_view> cells, long long line) {
  const std::size_t width = labels_.size();
  while (cells.size() > width && cells.back().empty()) cells.pop_back();
  if (cells.size() != width)
    throw TextError(name_, line, "row",
                    std::to_string(cells.size()) + " cells, expected " + std::to_string(width));
  const std::optional<double> t = ParseDouble(cells[0]);
  if (!t || !std::isfinite(*t))
    throw TextError(name_, line, labels_[0],
                    "expected a finite number, got '" + std::string(cells[0]) + "'");
  if (!times_.empty() && *t < times_.back())
    throw TextError(
        name_, line, labels_[0],
        "time runs backwards: " + FormatShortest(*t) + " after " + FormatShortest(times_.back()) +
            " on line " + std::to_string(last_line_) +
            (IsTimeLabel(labels_[0]) ? std::string()
                                     : " (the first of the " + std::to_string(labels_.size()) +
                                           " columns is read as time, and '" + labels_[0] +
                                           "' does not look like a time column)"));
  times_.push_back(*t);
  last_line_ = line;
  for (std::size_t j = 1; j < width; ++j) {
    if (cells[j].empty()) {
      values_.push_back(std::nan(""));
      continue;
    }
    const std::optional<double> v = ParseDouble(cells[j]);
    if (!v || std::isinf(*v))
      throw TextError(name_, line, labels_[j],
                      "expected a number, empty cell or NaN, got '" + std::string(cells[j]) + "'");
    values_.push_back(*v);
  }
}

void TableBuilder::Finish(TimeTable* table) {
  const Eigen::Index r = static_cast<Eigen::Index>(times_.size());
  const Eigen::Index c = static_cast<Eigen::Index>(labels_.size()) - 1;
  table->time = Eigen::Map<const VectorX>(times_.data(), r);
  table->values =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          values_.data(), r, c);
}

void CheckWritable(const TimeTable& table, std::string_view context, std::string_view forbidden,
                   int significant_digits) {
  const std::string where(context);
  table.CheckConsistent(where);
  if (significant_digits < 0 || significant_digits > 17)
    throw Error(where + ": significant_digits must be in [0, 17]");
  auto check_label = [&](const std::string& l) {
    if (IsBlank(l) || l.find_first_of(forbidden) != std::string::npos || Trim(l) != l)
      throw Error(where + ": column label '" + l +
                  "' is empty, has blanks around it or holds a separator or line break");
  };
  check_label(table.time_label);
  for (const std::string& l : table.labels) check_label(l);
  if (!table.time.allFinite()) throw Error(where + ": time holds a non-finite value");
  if (table.values.array().isInf().any())
    throw Error(where + ": values hold an infinite value (use NaN for missing samples)");
}

std::string FormatNumber(double x, int significant_digits) {
  return significant_digits == 0 ? FormatShortest(x) : FormatSignificant(x, significant_digits);
}

}  // namespace motid::internal
