#include "motid/io/csv.h"

#include <fstream>
#include <string>
#include <vector>

#include "motid/core/atomic_file.h"
#include "motid/core/error.h"
#include "table_util.h"
#include "text_util.h"

namespace motid {
namespace {

using internal::TextError;

void CheckDelimiter(char d, std::string_view context) {
  if (d != ',' && d != ';' && d != '\t' && d != '|')
    throw Error(std::string(context) + ": delimiter must be ',', ';', tab or '|'");
}

// Splits one line into cells, removing quotes; blanks around unquoted cells are trimmed.
std::vector<std::string> SplitCsv(std::string_view line, char delimiter, std::string_view name,
                                  long long line_number) {
  std::vector<std::string> cells;
  std::size_t i = 0;
  while (true) {
    std::string cell;
    while (i < line.size() && (line[i] == ' ' || (line[i] == '\t' && delimiter != '\t'))) ++i;
    if (i < line.size() && line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            cell += '"';
            i += 2;
            continue;
          }
          closed = true;
          ++i;
          break;
        }
        cell += line[i++];
      }
      if (!closed)
        throw TextError(name, line_number, "cell " + std::to_string(cells.size() + 1),
                        "unterminated quote");
      while (i < line.size() && (line[i] == ' ' || (line[i] == '\t' && delimiter != '\t'))) ++i;
      if (i < line.size() && line[i] != delimiter)
        throw TextError(name, line_number, "cell " + std::to_string(cells.size() + 1),
                        "text after the closing quote");
    } else {
      const std::size_t end = line.find(delimiter, i);
      cell = std::string(internal::Trim(
          line.substr(i, end == std::string_view::npos ? std::string_view::npos : end - i)));
      i = end == std::string_view::npos ? line.size() : end;
    }
    cells.push_back(std::move(cell));
    if (i >= line.size()) return cells;
    ++i;  // the delimiter
  }
}

std::string QuoteIfNeeded(const std::string& s, char delimiter) {
  if (s.find(delimiter) == std::string::npos && s.find('"') == std::string::npos &&
      (s.empty() || s.front() != '#'))
    return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

}  // namespace

bool IsTimeLabel(std::string_view label) { return internal::IsTimeLabel(label); }

TimeTable ReadCsv(std::istream& in, std::string_view name, const CsvOptions& options) {
  CheckDelimiter(options.delimiter, "ReadCsv");
  internal::LineReader reader(in, name);
  TimeTable table;
  internal::TableBuilder builder(name);
  bool have_labels = false;
  std::string line;
  while (reader.Next(&line)) {
    const std::string_view t = internal::Trim(line);
    if (t.empty()) continue;
    if (t.front() == '#') {
      if (have_labels) continue;
      const std::string_view body = internal::Trim(t.substr(1));
      const std::size_t eq = body.find('=');
      if (eq == std::string_view::npos) continue;
      const std::string key(internal::Trim(body.substr(0, eq)));
      const std::string value(internal::Trim(body.substr(eq + 1)));
      if (internal::ToLower(key) == "indegrees") {
        const std::string v = internal::ToLower(value);
        if (v != "yes" && v != "no" && v != "true" && v != "false")
          throw TextError(name, reader.line(), key, "expected yes or no, got '" + value + "'");
        table.in_degrees = InDegrees(
            v == "yes" || v == "true" ? InDegrees::State::kYes : InDegrees::State::kNo,
            std::string(name) + ":" + std::to_string(reader.line()) + ": # " + key + "=" + value);
      } else if (!key.empty()) {
        table.metadata.emplace_back(key, value);
      }
      continue;
    }
    const std::vector<std::string> cells = SplitCsv(line, options.delimiter, name, reader.line());
    const std::vector<std::string_view> views(cells.begin(), cells.end());
    if (!have_labels) {
      if (options.require_time_column && !views.empty() && !internal::IsTimeLabel(views[0]))
        throw TextError(name, reader.line(), "labels",
                        "the first of the " + std::to_string(views.size()) +
                            " columns must be time (labelled time or t), got '" +
                            std::string(views[0]) + "'");
      builder.SetLabels(views, reader.line(), &table);
      have_labels = true;
    } else {
      builder.AddRow(views, reader.line());
    }
  }
  if (in.bad()) throw TextError(name, reader.line(), "", "read failed");
  if (!have_labels) throw TextError(name, reader.line(), "header", "no header row");
  if (!table.in_degrees.known())
    table.in_degrees.reason = std::string(name) + ": no '# inDegrees=' comment line";
  builder.Finish(&table);
  return table;
}

TimeTable ReadCsv(const std::filesystem::path& path, const CsvOptions& options) {
  std::ifstream in;
  internal::OpenForReading(path, &in);
  return ReadCsv(in, internal::DisplayName(path), options);
}

void WriteCsv(std::ostream& out, const TimeTable& table, const CsvOptions& options) {
  CheckDelimiter(options.delimiter, "WriteCsv");
  internal::CheckWritable(table, "WriteCsv", "\r\n", options.significant_digits);
  const char d = options.delimiter;
  if (options.write_comments) {
    // Only a known unit is written; marker tables and others without angles have none.
    if (table.in_degrees.known()) out << "# inDegrees=" << table.in_degrees.Text() << "\n";
    for (const auto& [k, v] : table.metadata) {
      if (internal::ToLower(k) == "indegrees") continue;
      if (k.empty() || k.find_first_of("=\r\n") != std::string::npos ||
          v.find_first_of("\r\n") != std::string::npos)
        throw Error("WriteCsv: metadata key '" + k + "' or its value cannot be written");
      out << "# " << k << "=" << v << "\n";
    }
  }
  out << QuoteIfNeeded(table.time_label, d);
  for (const std::string& l : table.labels) out << d << QuoteIfNeeded(l, d);
  out << "\n";
  for (int i = 0; i < table.num_rows(); ++i) {
    out << internal::FormatNumber(table.time[i], options.significant_digits);
    for (int j = 0; j < table.num_columns(); ++j)
      out << d << internal::FormatNumber(table.values(i, j), options.significant_digits);
    out << "\n";
  }
}

void WriteCsv(const std::filesystem::path& path, const TimeTable& table,
              const CsvOptions& options) {
  WriteFileAtomically(path, [&](std::ostream& out) { WriteCsv(out, table, options); });
}

}  // namespace motid
