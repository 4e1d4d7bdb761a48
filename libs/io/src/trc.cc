#include "motid/io/trc.h"

#include <algorithm>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <vector>

#include "motid/core/atomic_file.h"
#include "motid/core/error.h"
#include "text_util.h"

namespace motid {
namespace {

using internal::TextError;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Drops empty cells at the end of a row (trailing tabs are common in TRC files).
void DropTrailingEmpty(std::vector<std::string_view>* cells, std::size_t keep) {
  while (cells->size() > keep && cells->back().empty()) cells->pop_back();
}

bool NextNonBlank(internal::LineReader* reader, std::string* line) {
  while (reader->Next(line))
    if (!internal::IsBlank(*line)) return true;
  return false;
}

void RequireLine(internal::LineReader* reader, std::string* line, std::string_view what) {
  if (!reader->Next(line))
    throw TextError(reader->name(), reader->line() + 1, what, "file ends before this line");
}

double ParseRate(const internal::LineReader& r, std::string_view field, std::string_view cell) {
  const std::optional<double> v = internal::ParseDouble(cell);
  if (!v || !std::isfinite(*v) || !(*v > 0.0))
    throw TextError(r.name(), r.line(), field,
                    "expected a positive rate in Hz, got '" + std::string(cell) + "'");
  return *v;
}

long long ParseCount(const internal::LineReader& r, std::string_view field, std::string_view cell,
                     long long min) {
  const std::optional<long long> v = internal::ParseInteger(cell);
  if (!v || *v < min)
    throw TextError(
        r.name(), r.line(), field,
        "expected an integer >= " + std::to_string(min) + ", got '" + std::string(cell) + "'");
  return *v;
}

TrcHeader ParseHeader(internal::LineReader* reader, LengthUnit* units) {
  TrcHeader h;
  std::string line;
  RequireLine(reader, &line, "PathFileType");
  std::vector<std::string_view> first = internal::SplitCells(line);
  if (first.empty() || first[0] != "PathFileType")
    throw TextError(reader->name(), reader->line(), "PathFileType",
                    "not a TRC file: line 1 must start with 'PathFileType'");
  if (first.size() > 1) h.path_file_type = first[1];
  if (first.size() > 3) h.file_name = first[3];

  RequireLine(reader, &line, "header field names");
  const std::string names_line = line;
  std::vector<std::string_view> names = internal::SplitCells(names_line);
  DropTrailingEmpty(&names, 0);
  RequireLine(reader, &line, "header field values");
  std::vector<std::string_view> values = internal::SplitCells(line);
  DropTrailingEmpty(&values, 0);
  if (names.size() != values.size())
    throw TextError(reader->name(), reader->line(), "header",
                    std::to_string(names.size()) + " field names on line " +
                        std::to_string(reader->line() - 1) + " but " +
                        std::to_string(values.size()) + " values");
  std::map<std::string, std::string_view, std::less<>> fields;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty())
      throw TextError(reader->name(), reader->line() - 1, "header",
                      "empty field name in column " + std::to_string(i + 1));
    if (!fields.emplace(std::string(names[i]), values[i]).second)
      throw TextError(reader->name(), reader->line() - 1, names[i], "field given twice");
  }
  auto require = [&](std::string_view key) {
    auto it = fields.find(key);
    if (it == fields.end())
      throw TextError(reader->name(), reader->line() - 1, key, "header field missing");
    return it->second;
  };
  const internal::LineReader& r = *reader;
  h.data_rate = ParseRate(r, "DataRate", require("DataRate"));
  h.num_frames = ParseCount(r, "NumFrames", require("NumFrames"), 0);
  const long long markers = ParseCount(r, "NumMarkers", require("NumMarkers"), 0);
  if (markers > std::numeric_limits<int>::max())
    throw TextError(r.name(), r.line(), "NumMarkers", "too large");
  h.num_markers = static_cast<int>(markers);
  h.units = std::string(require("Units"));
  const std::optional<LengthUnit> u = ParseLengthUnit(h.units);
  if (!u)
    throw TextError(r.name(), r.line(), "Units",
                    "unknown length unit '" + h.units + "' (expected m, cm or mm)");
  *units = *u;
  auto optional = [&](std::string_view key) -> std::optional<std::string_view> {
    auto it = fields.find(key);
    if (it == fields.end()) return std::nullopt;
    return it->second;
  };
  h.camera_rate = h.data_rate;
  h.orig_data_rate = h.data_rate;
  h.orig_num_frames = h.num_frames;
  if (auto v = optional("CameraRate")) h.camera_rate = ParseRate(r, "CameraRate", *v);
  if (auto v = optional("OrigDataRate")) h.orig_data_rate = ParseRate(r, "OrigDataRate", *v);
  if (auto v = optional("OrigDataStartFrame"))
    h.orig_data_start_frame = ParseCount(r, "OrigDataStartFrame", *v, 0);
  if (auto v = optional("OrigNumFrames")) h.orig_num_frames = ParseCount(r, "OrigNumFrames", *v, 0);
  return h;
}

std::string AxisName(int k) { return std::string(1, "XYZ"[k]); }

}  // namespace

MarkerTrajectories ReadTrc(std::istream& in, std::string_view name, TrcHeader* header_out) {
  internal::LineReader reader(in, name);
  MarkerTrajectories out;
  const TrcHeader header = ParseHeader(&reader, &out.source_units);
  const long long header_line = 3;

  std::string line;
  RequireLine(&reader, &line, "marker labels");
  {
    const std::vector<std::string_view> cells = internal::SplitCells(line);
    if (cells.size() < 2 || internal::ToLower(cells[0]) != "frame#" ||
        internal::ToLower(cells[1]) != "time")
      throw TextError(name, reader.line(), "labels", "line 4 must start with 'Frame#' and 'Time'");
    for (std::size_t i = 2; i < cells.size(); ++i) {
      if (cells[i].empty()) continue;
      for (std::size_t j = 0; j < out.labels.size(); ++j)
        if (out.labels[j] == cells[i])
          throw TextError(name, reader.line(), cells[i],
                          "marker label given twice (markers " + std::to_string(j + 1) + " and " +
                              std::to_string(out.labels.size() + 1) + ")");
      out.labels.emplace_back(cells[i]);
    }
  }
  if (static_cast<long long>(out.labels.size()) != header.num_markers)
    throw TextError(name, reader.line(), "NumMarkers",
                    "header says " + std::to_string(header.num_markers) + " markers but " +
                        std::to_string(out.labels.size()) + " labels are given");
  RequireLine(&reader, &line, "coordinate names");

  const std::size_t m = out.labels.size();
  const std::size_t width = 2 + 3 * m;
  const double to_metres = MetresPer(out.source_units);
  std::vector<double> values;
  std::vector<double> times;
  std::vector<int> frames;
  while (NextNonBlank(&reader, &line)) {
    if (static_cast<long long>(times.size()) >= header.num_frames)
      throw TextError(name, reader.line(), "NumFrames",
                      "more data rows than the " + std::to_string(header.num_frames) +
                          " declared on line " + std::to_string(header_line));
    std::vector<std::string_view> cells = internal::SplitCells(line);
    DropTrailingEmpty(&cells, width);
    if (cells.size() != width)
      throw TextError(name, reader.line(), "row",
                      std::to_string(cells.size()) + " cells, expected " + std::to_string(width) +
                          " (Frame#, Time and 3 x " + std::to_string(m) + " coordinates)");
    const std::optional<long long> frame = internal::ParseInteger(cells[0]);
    if (!frame || *frame < std::numeric_limits<int>::min() ||
        *frame > std::numeric_limits<int>::max())
      throw TextError(name, reader.line(), "Frame#",
                      "expected an integer, got '" + std::string(cells[0]) + "'");
    const std::optional<double> t = internal::ParseDouble(cells[1]);
    if (!t || !std::isfinite(*t))
      throw TextError(name, reader.line(), "Time",
                      "expected a finite number, got '" + std::string(cells[1]) + "'");
    if (!times.empty() && *t < times.back())
      throw TextError(name, reader.line(), "Time",
                      "time runs backwards: " + internal::FormatShortest(*t) + " after " +
                          internal::FormatShortest(times.back()) + " on the previous data row");
    frames.push_back(static_cast<int>(*frame));
    times.push_back(*t);
    for (std::size_t j = 0; j < m; ++j) {
      double xyz[3] = {kNaN, kNaN, kNaN};
      bool missing = false;
      for (int k = 0; k < 3; ++k) {
        const std::string_view cell = cells[2 + 3 * j + k];
        if (cell.empty()) {
          missing = true;
          continue;
        }
        const std::optional<double> v = internal::ParseDouble(cell);
        if (!v || std::isinf(*v))
          throw TextError(name, reader.line(), out.labels[j] + "." + AxisName(k),
                          "expected a number, empty cell or NaN, got '" + std::string(cell) + "'");
        if (std::isnan(*v)) missing = true;
        xyz[k] = *v * to_metres;
      }
      for (int k = 0; k < 3; ++k) values.push_back(missing ? kNaN : xyz[k]);
    }
  }
  if (in.bad()) throw TextError(name, reader.line(), "", "read failed");
  if (static_cast<long long>(times.size()) != header.num_frames)
    throw TextError(name, header_line, "NumFrames",
                    "header says " + std::to_string(header.num_frames) +
                        " frames but the file has " + std::to_string(times.size()) + " data rows");

  const Eigen::Index f = static_cast<Eigen::Index>(times.size());
  out.time = Eigen::Map<const VectorX>(times.data(), f);
  out.frame_numbers = Eigen::Map<const Eigen::VectorXi>(frames.data(), f);
  out.positions =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          values.data(), f, static_cast<Eigen::Index>(3 * m));
  out.rate = header.data_rate;
  if (header_out) *header_out = header;
  return out;
}

MarkerTrajectories ReadTrc(const std::filesystem::path& path, TrcHeader* header) {
  std::ifstream in;
  internal::OpenForReading(path, &in);
  return ReadTrc(in, internal::DisplayName(path), header);
}

void WriteTrc(std::ostream& out, const MarkerTrajectories& markers, std::string_view file_name,
              const TrcWriteOptions& options) {
  markers.CheckConsistent("WriteTrc");
  for (const std::string& l : markers.labels)
    if (l.empty() || l.find_first_of("\t\r\n") != std::string::npos || internal::IsBlank(l))
      throw Error("WriteTrc: marker label '" + l + "' is empty or holds a tab or line break");
  if (options.significant_digits < 0 || options.significant_digits > 17)
    throw Error("WriteTrc: significant_digits must be in [0, 17]");
  if ((markers.positions.array().isInf()).any())
    throw Error("WriteTrc: positions hold an infinite value (use NaN for missing samples)");
  const int f = markers.num_frames();
  const int m = markers.num_markers();
  auto frame_number = [&](int i) -> long long {
    return markers.frame_numbers.size() == f ? markers.frame_numbers[i] : i + 1;
  };
  const double scale = 1.0 / MetresPer(options.units);
  const std::string rate = internal::FormatShortest(markers.rate);
  out << "PathFileType\t4\t(X/Y/Z)\t" << file_name << "\n";
  out << "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame"
         "\tOrigNumFrames\n";
  out << rate << "\t" << internal::FormatShortest(options.camera_rate.value_or(markers.rate))
      << "\t" << f << "\t" << m << "\t" << ToString(options.units) << "\t"
      << internal::FormatShortest(options.orig_data_rate.value_or(markers.rate)) << "\t"
      << options.orig_data_start_frame.value_or(f > 0 ? std::max<long long>(frame_number(0), 0) : 1)
      << "\t" << options.orig_num_frames.value_or(f) << "\n";
  out << "Frame#\tTime";
  for (const std::string& l : markers.labels) out << "\t" << l << "\t\t";
  out << "\n\t";
  for (int j = 1; j <= m; ++j) out << "\tX" << j << "\tY" << j << "\tZ" << j;
  out << "\n\n";
  for (int i = 0; i < f; ++i) {
    out << frame_number(i) << "\t" << internal::FormatShortest(markers.time[i]);
    for (int j = 0; j < m; ++j) {
      const bool missing = markers.IsMissing(i, j);
      for (int k = 0; k < 3; ++k) {
        out << "\t";
        if (missing) {
          if (!options.missing_as_empty) out << "NaN";
        } else {
          const double x = markers.positions(i, 3 * j + k);
          out << (options.significant_digits == 0
                      ? internal::FormatShortestScaled(x, scale, MetresPer(options.units))
                      : internal::FormatSignificant(x * scale, options.significant_digits));
        }
      }
    }
    out << "\n";
  }
}

void WriteTrc(const std::filesystem::path& path, const MarkerTrajectories& markers,
              const TrcWriteOptions& options) {
  WriteFileAtomically(
      path, [&](std::ostream& out) { WriteTrc(out, markers, path.filename().string(), options); });
}

}  // namespace motid
