#include "motid/io/trajectory_file.h"

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "motid/core/atomic_file.h"
#include "motid/core/error.h"
#include "motid/io/csv.h"
#include "text_util.h"

namespace motid {
namespace {

constexpr std::array<TrajectoryQuantity, 4> kQuantities = {
    TrajectoryQuantity::kQ, TrajectoryQuantity::kQd, TrajectoryQuantity::kQdd,
    TrajectoryQuantity::kTau};

using internal::TextError;

// The quantity and name a column label stands for. `known` is the set of expected names (may
// be empty: any name).
struct Column {
  TrajectoryQuantity quantity;
  std::string name;
};

std::optional<Column> ParseLabel(const std::string& label, const std::set<std::string>& known) {
  auto ok = [&](const std::string& n) { return !n.empty() && (known.empty() || known.count(n)); };
  // Exact names first: a coordinate may itself be called "q_x".
  if (!known.empty() && known.count(label)) return Column{TrajectoryQuantity::kQ, label};
  for (TrajectoryQuantity q : kQuantities) {
    const std::string p = ToString(q);
    if (label.rfind(p + ":", 0) == 0 && ok(label.substr(p.size() + 1)))
      return Column{q, label.substr(p.size() + 1)};
  }
  // Legacy "qdd_x" before "qd_x" before "q_x": longer prefixes first.
  for (TrajectoryQuantity q : {TrajectoryQuantity::kQdd, TrajectoryQuantity::kQd,
                               TrajectoryQuantity::kTau, TrajectoryQuantity::kQ}) {
    const std::string p = std::string(ToString(q)) + "_";
    if (label.rfind(p, 0) == 0 && ok(label.substr(p.size())))
      return Column{q, label.substr(p.size())};
  }
  if (known.empty() && label.find(':') == std::string::npos)
    return Column{TrajectoryQuantity::kQ, label};
  return std::nullopt;
}

// Line numbers of the label row and of each data row (blank and comment lines skipped).
std::vector<long long> RowLines(const std::string& text) {
  std::vector<long long> lines;
  std::istringstream in(text);
  internal::LineReader reader(in, "");
  std::string line;
  while (reader.Next(&line)) {
    const std::string_view t = internal::Trim(line);
    if (t.empty() || t.front() == '#') continue;
    lines.push_back(reader.line());
  }
  return lines;
}

}  // namespace

const char* ToString(TrajectoryQuantity quantity) {
  switch (quantity) {
    case TrajectoryQuantity::kQ:
      return "q";
    case TrajectoryQuantity::kQd:
      return "qd";
    case TrajectoryQuantity::kQdd:
      return "qdd";
    case TrajectoryQuantity::kTau:
      return "tau";
  }
  return "?";
}

const MatrixX& SampledTrajectory::values(TrajectoryQuantity quantity) const {
  switch (quantity) {
    case TrajectoryQuantity::kQd:
      return qd;
    case TrajectoryQuantity::kQdd:
      return qdd;
    case TrajectoryQuantity::kTau:
      return tau;
    case TrajectoryQuantity::kQ:
      break;
  }
  return q;
}

MatrixX& SampledTrajectory::values(TrajectoryQuantity quantity) {
  return const_cast<MatrixX&>(std::as_const(*this).values(quantity));
}

void SampledTrajectory::CheckConsistent(std::string_view context) const {
  const std::string where(context);
  std::set<std::string> seen;
  for (const std::string& n : names)
    if (internal::IsBlank(n) || !seen.insert(n).second)
      throw Error(where + ": coordinate name '" + n + "' is empty or repeated");
  if (q.cols() == 0 && !names.empty()) throw Error(where + ": no q values");
  for (TrajectoryQuantity k : kQuantities) {
    const MatrixX& v = values(k);
    if (v.cols() == 0) continue;
    if (v.rows() != time.size() || v.cols() != num_coordinates())
      throw Error(where + ": " + ToString(k) + " is " + std::to_string(v.rows()) + " x " +
                  std::to_string(v.cols()) + ", expected " + std::to_string(time.size()) + " x " +
                  std::to_string(num_coordinates()));
  }
  for (int i = 0; i < num_samples(); ++i) {
    if (!std::isfinite(time[i])) throw Error(where + ": time " + std::to_string(i) + " not finite");
    if (i > 0 && !(time[i] > time[i - 1]))
      throw Error(where + ": time is not strictly increasing at sample " + std::to_string(i) +
                  " (" + internal::FormatShortest(time[i]) + " after " +
                  internal::FormatShortest(time[i - 1]) + ")");
  }
}

SampledTrajectory ReadTrajectory(std::istream& in, std::string_view name,
                                 const TrajectoryReadOptions& options) {
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw TextError(name, 0, "", "read failed");
  const std::string text = buffer.str();
  std::istringstream table_in(text);
  const TimeTable table = ReadCsv(table_in, name, {.require_time_column = true});
  const std::vector<long long> lines = RowLines(text);
  const long long label_line = lines.empty() ? 1 : lines[0];

  const std::set<std::string> known(options.names.begin(), options.names.end());
  SampledTrajectory t;
  t.names = options.names;
  t.time = table.time;
  t.metadata = table.metadata;
  // Column of each (quantity, name); names in file order unless given.
  std::map<std::pair<TrajectoryQuantity, std::string>, int> where;
  for (int c = 0; c < table.num_columns(); ++c) {
    const std::string& label = table.labels[c];
    const std::optional<Column> col = ParseLabel(label, known);
    if (!col) {
      std::string expected = "q:<name>, qd:<name>, qdd:<name> or tau:<name>";
      if (!known.empty()) {
        std::string list;
        for (const std::string& n : options.names) list += (list.empty() ? "" : ", ") + n;
        expected += " for the coordinates " + list;
      }
      throw TextError(name, label_line, label, "unknown column (expected " + expected + ")");
    }
    if (!where.emplace(std::make_pair(col->quantity, col->name), c).second)
      throw TextError(name, label_line, label,
                      std::string("a second column for ") + ToString(col->quantity) + " of '" +
                          col->name + "'");
    if (options.names.empty() && col->quantity == TrajectoryQuantity::kQ)
      t.names.push_back(col->name);
  }
  // Each quantity is given for all coordinates or none; q always.
  const int n = t.num_coordinates();
  const Eigen::Index rows = table.num_rows();
  std::set<std::string> names(t.names.begin(), t.names.end());
  for (const auto& [key, c] : where)
    if (!names.count(key.second))
      throw TextError(name, label_line, table.labels[c],
                      "no q column for '" + key.second + "' (q:" + key.second + ")");
  for (TrajectoryQuantity k : kQuantities) {
    int present = 0;
    std::string missing;
    for (const std::string& nm : t.names) {
      if (where.count({k, nm}))
        ++present;
      else if (missing.empty())
        missing = nm;
    }
    const bool required =
        k == TrajectoryQuantity::kQ ||
        std::find(options.required.begin(), options.required.end(), k) != options.required.end();
    if (present == 0 && !required) continue;
    if (present < n)
      throw TextError(name, label_line, "labels",
                      std::string("no column ") + ToString(k) + ":" + missing + " (" +
                          std::to_string(present) + " of the " + std::to_string(n) + " " +
                          ToString(k) + " columns are given)");
    MatrixX& v = t.values(k);
    v.resize(rows, n);
    for (int j = 0; j < n; ++j) v.col(j) = table.values.col(where.at({k, t.names[j]}));
  }
  for (Eigen::Index i = 1; i < rows; ++i)
    if (!(t.time[i] > t.time[i - 1]))
      throw TextError(name, static_cast<std::size_t>(i + 1) < lines.size() ? lines[i + 1] : 0,
                      table.time_label,
                      "time " + internal::FormatShortest(t.time[i]) +
                          " repeats the previous sample's (times must increase)");
  return t;
}

SampledTrajectory ReadTrajectory(const std::filesystem::path& path,
                                 const TrajectoryReadOptions& options) {
  std::ifstream in;
  internal::OpenForReading(path, &in);
  return ReadTrajectory(in, internal::DisplayName(path), options);
}

void WriteTrajectory(std::ostream& out, const SampledTrajectory& trajectory) {
  trajectory.CheckConsistent("WriteTrajectory");
  TimeTable table;
  table.time = trajectory.time;
  table.metadata = trajectory.metadata;
  std::vector<const MatrixX*> blocks;
  for (TrajectoryQuantity k : kQuantities) {
    if (!trajectory.has(k)) continue;
    for (const std::string& n : trajectory.names) {
      if (n.find_first_of(",\"\r\n") != std::string::npos || internal::Trim(n) != n)
        throw Error("WriteTrajectory: coordinate name '" + n + "' cannot be a column label");
      table.labels.push_back(std::string(ToString(k)) + ":" + n);
    }
    blocks.push_back(&trajectory.values(k));
  }
  table.values.resize(trajectory.num_samples(), static_cast<Eigen::Index>(table.labels.size()));
  Eigen::Index c = 0;
  for (const MatrixX* b : blocks) {
    table.values.middleCols(c, b->cols()) = *b;
    c += b->cols();
  }
  WriteCsv(out, table, {.write_comments = !table.metadata.empty()});
}

void WriteTrajectory(const std::filesystem::path& path, const SampledTrajectory& trajectory) {
  WriteFileAtomically(path, [&](std::ostream& out) { WriteTrajectory(out, trajectory); });
}

}  // namespace motid
