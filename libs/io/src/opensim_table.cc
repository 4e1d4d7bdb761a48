#include "motid/io/opensim_table.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <vector>

#include "motid/core/atomic_file.h"
#include "motid/core/error.h"
#include "table_util.h"
#include "text_util.h"

namespace motid {
namespace {

using internal::TextError;

struct HeaderCount {
  long long value = -1;  // -1: absent
  long long line = 0;
};

HeaderCount ParseHeaderCount(const internal::LineReader& r, std::string_view key,
                             std::string_view value) {
  const std::optional<long long> v = internal::ParseInteger(value);
  if (!v || *v < 0)
    throw TextError(r.name(), r.line(), key,
                    "expected a non-negative integer, got '" + std::string(value) + "'");
  return {*v, r.line()};
}

// A free-text header line that names the unit of the angles, as OpenSim writes "Angles are in
// degrees." in .mot files without an inDegrees line: true for degrees, false for radians.
std::optional<bool> AngleUnitInWords(std::string_view text) {
  const std::string t = internal::ToLower(text);
  if (t.find("angle") == std::string::npos) return std::nullopt;
  const bool degrees = t.find("in degrees") != std::string::npos;
  const bool radians = t.find("in radians") != std::string::npos;
  if (degrees == radians) return std::nullopt;
  return degrees;
}

}  // namespace

TimeTable ReadOpenSimTable(std::istream& in, std::string_view name) {
  internal::LineReader reader(in, name);
  TimeTable table;
  HeaderCount rows, columns;
  InDegrees stated, words;  // from an inDegrees line, from the header's text
  long long words_line = 0;
  std::string line;
  bool ended = false;
  while (reader.Next(&line)) {
    const std::string_view t = internal::Trim(line);
    if (t == "endheader") {
      ended = true;
      break;
    }
    const std::size_t eq = t.find('=');
    if (eq == std::string_view::npos) {
      if (reader.line() == 1) {
        table.name = std::string(t);
      } else if (const std::optional<bool> d = AngleUnitInWords(t)) {
        words = InDegrees(*d ? InDegrees::State::kYes : InDegrees::State::kNo,
                          std::string(name) + ":" + std::to_string(reader.line()) +
                              ": header text '" + std::string(t) + "'");
        words_line = reader.line();
      }
      continue;  // free text
    }
    const std::string key(internal::Trim(t.substr(0, eq)));
    const std::string_view value = internal::Trim(t.substr(eq + 1));
    const std::string lower = internal::ToLower(key);
    if (lower == "nrows") {
      rows = ParseHeaderCount(reader, key, value);
    } else if (lower == "ncolumns") {
      columns = ParseHeaderCount(reader, key, value);
    } else if (lower == "indegrees") {
      const std::string v = internal::ToLower(value);
      const std::string why = std::string(name) + ":" + std::to_string(reader.line()) + ": " + key +
                              "=" + std::string(value);
      if (v == "yes" || v == "true") {
        stated = InDegrees(InDegrees::State::kYes, why);
      } else if (v == "no" || v == "false") {
        stated = InDegrees(InDegrees::State::kNo, why);
      } else {
        throw TextError(name, reader.line(), key,
                        "expected yes or no, got '" + std::string(value) + "'");
      }
    } else if (!key.empty()) {
      table.metadata.emplace_back(key, std::string(value));
    }
  }
  if (in.bad()) throw TextError(name, reader.line(), "", "read failed");
  if (!ended) throw TextError(name, reader.line(), "endheader", "no 'endheader' line");
  if (stated.known() && words.known() && !(stated == words))
    throw TextError(name, words_line, "inDegrees",
                    "the header text says angles are in " +
                        std::string(words ? "degrees" : "radians") + " but " + stated.reason);
  if (stated.known())
    table.in_degrees = stated;
  else if (words.known())
    table.in_degrees = words;
  else
    table.in_degrees = InDegrees(
        InDegrees::State::kUnknown,
        std::string(name) + ": no inDegrees line and no header text naming the angle unit");

  internal::TableBuilder builder(name);
  bool have_labels = false;
  while (reader.Next(&line)) {
    if (internal::IsBlank(line)) continue;
    std::vector<std::string_view> cells = internal::SplitCells(line);
    if (!have_labels) {
      builder.SetLabels(cells, reader.line(), &table);
      have_labels = true;
      if (columns.value >= 0 && columns.value != table.num_columns() + 1)
        throw TextError(name, columns.line, "nColumns",
                        "header says " + std::to_string(columns.value) + " columns but line " +
                            std::to_string(reader.line()) + " has " +
                            std::to_string(table.num_columns() + 1) + " labels");
      continue;
    }
    if (rows.value >= 0 && builder.num_rows() >= rows.value)
      throw TextError(name, reader.line(), "nRows",
                      "more data rows than the " + std::to_string(rows.value) +
                          " declared on line " + std::to_string(rows.line));
    builder.AddRow(cells, reader.line());
  }
  if (in.bad()) throw TextError(name, reader.line(), "", "read failed");
  if (!have_labels)
    throw TextError(name, reader.line() + 1, "labels", "file ends before the column labels");
  if (rows.value >= 0 && builder.num_rows() != rows.value)
    throw TextError(name, rows.line, "nRows",
                    "header says " + std::to_string(rows.value) + " rows but the file has " +
                        std::to_string(builder.num_rows()));
  builder.Finish(&table);
  return table;
}

TimeTable ReadOpenSimTable(const std::filesystem::path& path) {
  std::ifstream in;
  internal::OpenForReading(path, &in);
  return ReadOpenSimTable(in, internal::DisplayName(path));
}

void WriteOpenSimTable(std::ostream& out, const TimeTable& table, std::string_view default_name,
                       const OpenSimTableWriteOptions& options) {
  internal::CheckWritable(table, "WriteOpenSimTable", "\t\r\n", options.significant_digits);
  for (const auto& [k, v] : table.metadata)
    if (k.empty() || k.find_first_of("=\r\n") != std::string::npos ||
        v.find_first_of("\r\n") != std::string::npos || internal::Trim(k) != k)
      throw Error("WriteOpenSimTable: metadata key '" + k + "' or its value cannot be written");
  const std::string name = table.name.empty() ? std::string(default_name) : table.name;
  if (name.find_first_of("=\r\n") != std::string::npos || internal::Trim(name) == "endheader")
    throw Error("WriteOpenSimTable: table name '" + name + "' cannot be written");
  out << name << "\n";
  const std::string version = table.Metadata("version");
  out << "version=" << (version.empty() ? "1" : version) << "\n";
  out << "nRows=" << table.num_rows() << "\n";
  out << "nColumns=" << table.num_columns() + 1 << "\n";
  // An unknown unit stays unknown: no inDegrees line rather than a guess.
  if (table.in_degrees.known()) out << "inDegrees=" << table.in_degrees.Text() << "\n";
  for (const auto& [k, v] : table.metadata) {
    const std::string lower = internal::ToLower(k);
    if (lower == "version" || lower == "nrows" || lower == "ncolumns" || lower == "indegrees")
      continue;
    out << k << "=" << v << "\n";
  }
  out << "endheader\n";
  out << table.time_label;
  for (const std::string& l : table.labels) out << "\t" << l;
  // A lone label holding blanks would read back as several; a trailing tab keeps it one cell.
  if (table.labels.empty()) out << "\t";
  out << "\n";
  for (int i = 0; i < table.num_rows(); ++i) {
    out << internal::FormatNumber(table.time[i], options.significant_digits);
    for (int j = 0; j < table.num_columns(); ++j)
      out << "\t" << internal::FormatNumber(table.values(i, j), options.significant_digits);
    out << "\n";
  }
}

void WriteOpenSimTable(const std::filesystem::path& path, const TimeTable& table,
                       const OpenSimTableWriteOptions& options) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    WriteOpenSimTable(out, table, path.stem().string(), options);
  });
}

}  // namespace motid
