#include "motid/io/time_table.h"

#include <algorithm>

#include "motid/core/error.h"

namespace motid {

const char* InDegrees::Text() const {
  return state == State::kYes ? "yes" : state == State::kNo ? "no" : "unknown";
}

int TimeTable::Find(std::string_view label) const {
  for (int i = 0; i < num_columns(); ++i)
    if (labels[i] == label) return i;
  return -1;
}

std::string TimeTable::Metadata(std::string_view key) const {
  for (const auto& [k, v] : metadata)
    if (k == key) return v;
  return {};
}

void TimeTable::CheckConsistent(std::string_view context) const {
  const std::string where(context);
  if (values.cols() != static_cast<Eigen::Index>(labels.size()))
    throw Error(where + ": values has " + std::to_string(values.cols()) + " columns but " +
                std::to_string(labels.size()) + " labels are given");
  if (time.size() != values.rows())
    throw Error(where + ": time has " + std::to_string(time.size()) + " samples, values " +
                std::to_string(values.rows()) + " rows");
}

void ConvertAngles(TimeTable* table, AngleUnit unit,
                   const std::vector<std::string>& angular_labels) {
  std::vector<int> columns;
  for (const std::string& l : angular_labels) {
    const int c = table->Find(l);
    if (c < 0) throw Error("ConvertAngles: no column labelled '" + l + "'");
    columns.push_back(c);
  }
  std::sort(columns.begin(), columns.end());
  columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
  if (!table->in_degrees.known())
    throw Error("ConvertAngles: the angle unit of the table is not known (" +
                table->in_degrees.reason +
                "); say whether its angles are in degrees or radians before converting");
  const AngleUnit from = table->in_degrees ? AngleUnit::kDegree : AngleUnit::kRadian;
  const double f = AngleScale(from, unit);
  if (f != 1.0)
    for (int c : columns) table->values.col(c) *= f;
  table->in_degrees = unit == AngleUnit::kDegree;
}

}  // namespace motid
