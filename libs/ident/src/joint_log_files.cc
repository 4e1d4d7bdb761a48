#include "motid/ident/joint_log_files.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "motid/core/error.h"
#include "motid/core/text_file.h"
#include "motid/io/csv.h"
#include "motid/model/coordinate_names.h"

namespace motid {
namespace {

namespace fs = std::filesystem;

bool ParseCell(const std::string& cell, double* value) {
  const char* begin = cell.c_str();
  char* end = nullptr;
  *value = std::strtod(begin, &end);
  if (end == begin) return false;
  while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
  return *end == '\0';
}

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (char c : line) {
    if (c == ',' || c == ';' || c == '\t' || c == ' ') {
      if (!cell.empty()) cells.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  if (!cell.empty()) cells.push_back(cell);
  return cells;
}

/// A table of numbers with `columns` columns and an optional header row (a first line that is
/// not all numbers). Non-finite cells are errors naming the file, line and column.
MatrixX ReadNumberTable(const fs::path& path, int columns, const std::string& what) {
  std::istringstream in(ReadTextFile(path, what));
  std::vector<double> values;
  int line_number = 0, rows = 0;
  bool first = true;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    const std::vector<std::string> cells = SplitCells(line);
    if (cells.empty() || cells[0][0] == '#') continue;
    std::vector<double> row(cells.size());
    bool numeric = true;
    for (std::size_t k = 0; k < cells.size(); ++k)
      numeric = numeric && ParseCell(cells[k], &row[k]);
    if (first && !numeric) {  // header row
      first = false;
      if (static_cast<int>(cells.size()) != columns)
        throw Error(path.string() + ":" + std::to_string(line_number) + ": " +
                    std::to_string(cells.size()) + " columns in the header, expected " +
                    std::to_string(columns) + " (one per joint)");
      continue;
    }
    first = false;
    if (static_cast<int>(cells.size()) != columns)
      throw Error(path.string() + ":" + std::to_string(line_number) + ": " +
                  std::to_string(cells.size()) + " values, expected " + std::to_string(columns) +
                  " (one per joint)");
    for (int k = 0; k < columns; ++k) {
      if (!ParseCell(cells[k], &row[k]))
        throw Error(path.string() + ":" + std::to_string(line_number) + ": column " +
                    std::to_string(k + 1) + ": '" + cells[k] + "' is not a number");
      if (!std::isfinite(row[k]))
        throw Error(path.string() + ":" + std::to_string(line_number) + ": column " +
                    std::to_string(k + 1) + ": NaN or infinite sample");
      values.push_back(row[k]);
    }
    ++rows;
  }
  MatrixX out(rows, columns);
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < columns; ++k) out(r, k) = values[static_cast<std::size_t>(r) * columns + k];
  return out;
}

/// One number per line, sample-major with `per_sample` numbers per sample.
MatrixX ReadStacked(const fs::path& path, int per_sample, const std::string& what) {
  const MatrixX column = ReadNumberTable(path, 1, what);
  if (column.rows() % per_sample != 0)
    throw Error(path.string() + ": " + std::to_string(column.rows()) +
                " numbers are not whole samples of " + std::to_string(per_sample) + " joints");
  MatrixX out(column.rows() / per_sample, per_sample);
  for (Eigen::Index r = 0; r < out.rows(); ++r)
    for (int k = 0; k < per_sample; ++k) out(r, k) = column(r * per_sample + k, 0);
  return out;
}

JointLogs ReadCsvSignals(const fs::path& path, const Model& model) {
  const TimeTable table = ReadCsv(path);
  const std::vector<std::string> joints = CoordinateNames(model);
  const int nv = model.nv();
  std::vector<int> q(nv, -1), qd(nv, -1), tau(nv, -1);
  for (int c = 0; c < table.num_columns(); ++c) {
    const std::string& label = table.labels[c];
    const std::size_t colon = label.find(':');
    const std::string kind = colon == std::string::npos ? "" : label.substr(0, colon);
    const std::string joint = colon == std::string::npos ? "" : label.substr(colon + 1);
    const auto it = std::find(joints.begin(), joints.end(), joint);
    // Accelerations of a trajectory file (trajectory_file.h) are not used: identification
    // differentiates the filtered positions itself.
    if (kind == "qdd" && it != joints.end()) continue;
    std::vector<int>* target = kind == "q"     ? &q
                               : kind == "qd"  ? &qd
                               : kind == "tau" ? &tau
                                               : nullptr;
    if (target == nullptr || it == joints.end()) {
      std::string list;
      for (const std::string& j : joints) list += (list.empty() ? "" : ", ") + j;
      throw Error(path.string() + ": unknown column '" + label +
                  "' (expected q:<joint>, qd:<joint>, qdd:<joint> or tau:<joint> for the joints " +
                  list + ")");
    }
    (*target)[it - joints.begin()] = c;
  }
  for (int j = 0; j < nv; ++j) {
    if (q[j] < 0) throw Error(path.string() + ": no column q:" + joints[j]);
    if (tau[j] < 0) throw Error(path.string() + ": no column tau:" + joints[j]);
  }
  const bool has_qd = std::find(qd.begin(), qd.end(), -1) == qd.end();
  const int n = table.num_rows();
  JointLogs s{table.time, MatrixX(n, nv), has_qd ? MatrixX(n, nv) : MatrixX(), MatrixX(n, nv)};
  for (int r = 0; r < n; ++r) {
    if (!std::isfinite(table.time[r]))
      throw Error(path.string() + ": data row " + std::to_string(r + 1) + ": time is missing");
    for (int j = 0; j < nv; ++j) {
      const auto get = [&](int column) {
        const double v = table.values(r, column);
        if (!std::isfinite(v))
          throw Error(path.string() + ": data row " + std::to_string(r + 1) +
                      " (t = " + std::to_string(table.time[r]) + " s): column '" +
                      table.labels[column] + "' is missing, NaN or infinite");
        return v;
      };
      s.q(r, j) = get(q[j]);
      s.tau(r, j) = get(tau[j]);
      if (has_qd) s.qd(r, j) = get(qd[j]);
    }
  }
  return s;
}

}  // namespace

JointLogs ReadJointLogs(const JointLogFiles& d, const Model& model) {
  if (d.layout == JointLogFiles::Layout::kCsv) return ReadCsvSignals(d.csv, model);
  const int nv = model.nv();
  const auto read = [&](const fs::path& p, const std::string& what) {
    return d.layout == JointLogFiles::Layout::kTables ? ReadNumberTable(p, nv, what)
                                                      : ReadStacked(p, nv, what);
  };
  JointLogs s;
  s.q = read(d.q, "joint positions");
  s.tau = read(d.tau, "torques");
  if (!d.qd.empty()) s.qd = read(d.qd, "joint velocities");
  const auto mismatch = [&](const fs::path& other, Eigen::Index rows) {
    if (rows != s.q.rows())
      throw Error(other.string() + ": " + std::to_string(rows) + " samples, but " + d.q.string() +
                  " has " + std::to_string(s.q.rows()));
  };
  mismatch(d.tau, s.tau.rows());
  if (!d.qd.empty()) mismatch(d.qd, s.qd.rows());
  if (!d.time.empty()) {
    const MatrixX t = ReadNumberTable(d.time, 1, "sample times");
    mismatch(d.time, t.rows());
    s.t = t.col(0);
  } else {
    s.t = VectorX::LinSpaced(s.q.rows(), 0.0, static_cast<double>(s.q.rows() - 1) / d.rate_hz);
  }
  return s;
}

}  // namespace motid
