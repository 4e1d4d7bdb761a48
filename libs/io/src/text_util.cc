#include "text_util.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace motid::internal {

Error TextError(std::string_view name, long long line, std::string_view field,
                std::string_view message) {
  std::string s(name);
  if (line > 0) {
    s += ':';
    s += std::to_string(line);
  }
  s += ": ";
  if (!field.empty()) {
    s += field;
    s += ": ";
  }
  s += message;
  return Error(s);
}

bool LineReader::Next(std::string* line) {
  if (!std::getline(in_, *line)) return false;
  ++line_;
  if (!line->empty() && line->back() == '\r') line->pop_back();
  return true;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool IsBlank(std::string_view s) { return Trim(s).empty(); }

std::string ToLower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

bool StartsWith(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

std::vector<std::string_view> SplitOn(std::string_view s, char separator) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = s.find(separator, start);
    if (end == std::string_view::npos) {
      cells.push_back(s.substr(start));
      return cells;
    }
    cells.push_back(s.substr(start, end - start));
    start = end + 1;
  }
}

std::vector<std::string_view> SplitBlanks(std::string_view s) {
  std::vector<std::string_view> cells;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    const std::size_t start = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i > start) cells.push_back(s.substr(start, i - start));
  }
  return cells;
}

std::vector<std::string_view> SplitCells(std::string_view s) {
  if (s.find('\t') == std::string_view::npos) return SplitBlanks(s);
  std::vector<std::string_view> cells = SplitOn(s, '\t');
  for (std::string_view& c : cells) c = Trim(c);
  return cells;
}

std::optional<double> ParseDouble(std::string_view s) {
  s = Trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return std::nullopt;
  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  // Out-of-range values (1e999) are reported as errors rather than silently saturated.
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return x;
}

std::optional<long long> ParseInteger(std::string_view s) {
  s = Trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return std::nullopt;
  long long x = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return x;
}

std::string FormatShortest(double x) {
  if (std::isnan(x)) return "NaN";
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), x);
  if (ec != std::errc()) return FormatSignificant(x, 17);
  return std::string(buf, ptr);
}

std::string FormatShortestScaled(double x, double scale, double back) {
  if (std::isnan(x)) return "NaN";
  const double y = x * scale;
  if (!std::isfinite(y)) return FormatShortest(y);
  for (int digits = 1; digits <= 15; ++digits) {
    std::string s = FormatSignificant(y, digits);
    const std::optional<double> v = ParseDouble(s);
    if (v && *v * back == x) return s;
  }
  // A change of units: the text of the value in the new units rarely reads back to the very same
  // double; its neighbours are as close as the conversion itself can be.
  const double below = std::nextafter(x, -INFINITY), above = std::nextafter(x, INFINITY);
  for (int digits = 1; digits <= 15; ++digits) {
    std::string s = FormatSignificant(y, digits);
    const std::optional<double> v = ParseDouble(s);
    if (v && (*v * back == below || *v * back == above)) return s;
  }
  for (int digits = 16; digits <= 17; ++digits) {
    std::string s = FormatSignificant(y, digits);
    const std::optional<double> v = ParseDouble(s);
    if (v && *v * back == x) return s;
  }
  return FormatShortest(y);
}

std::string FormatSignificant(double x, int significant) {
  if (std::isnan(x)) return "NaN";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*g", significant, x);
  return buf;
}

void OpenForReading(const std::filesystem::path& path, std::ifstream* in) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error(path.string() + ": is a folder, not a file");
  in->open(path, std::ios::binary);
  if (!*in) throw Error(path.string() + ": cannot open for reading: " + std::strerror(errno));
}

std::vector<std::uint8_t> ReadFileBytes(const std::filesystem::path& path) {
  std::ifstream in;
  OpenForReading(path, &in);
  std::vector<std::uint8_t> bytes;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof(buf));
    bytes.insert(bytes.end(), buf, buf + in.gcount());
  }
  if (in.bad()) throw Error(path.string() + ": read failed");
  return bytes;
}

}  // namespace motid::internal
