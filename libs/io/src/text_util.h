// Line reading, splitting and strict number parsing shared by the text-format readers.
#pragma once

#include <cstdint>
#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "motid/core/error.h"

namespace motid::internal {

/// "name:line: field: message" (field omitted when empty, line when 0).
Error TextError(std::string_view name, long long line, std::string_view field,
                std::string_view message);

/// Reads lines one at a time, dropping a trailing '\r', and counts them from 1.
class LineReader {
 public:
  LineReader(std::istream& in, std::string_view name) : in_(in), name_(name) {}
  /// False at the end of the input.
  bool Next(std::string* line);
  /// Number of the line last returned by Next().
  long long line() const { return line_; }
  std::string_view name() const { return name_; }

 private:
  std::istream& in_;
  std::string name_;
  long long line_ = 0;
};

std::string_view Trim(std::string_view s);
bool IsBlank(std::string_view s);
std::string ToLower(std::string_view s);
bool StartsWith(std::string_view s, std::string_view prefix);

/// Cells between tabs (an empty line gives one empty cell).
std::vector<std::string_view> SplitOn(std::string_view s, char separator);
/// Runs of non-blank characters.
std::vector<std::string_view> SplitBlanks(std::string_view s);
/// Tab-separated cells if the line holds a tab, otherwise runs of non-blank characters; cells
/// are trimmed.
std::vector<std::string_view> SplitCells(std::string_view s);

/// A decimal number occupying all of `s` (blanks around it allowed; a leading '+' allowed).
/// "nan" and "inf" in any case are accepted; the caller decides whether they are valid.
std::optional<double> ParseDouble(std::string_view s);
/// A decimal integer occupying all of `s`.
std::optional<long long> ParseInteger(std::string_view s);

/// Shortest text that reads back to the same double; "NaN" for NaN.
std::string FormatShortest(double x);
/// The shortest text t of `x * scale` such that ParseDouble(t) * back == x: the value in other
/// units that a reader multiplying by `back` turns into exactly `x` again. Where that takes more
/// than 15 digits (after a change of units), the shortest t of at most 15 digits that reads back
/// to a neighbour of x (1 ulp, the size of the conversion's own rounding); FormatShortest of
/// x * scale when there is neither. "NaN" for NaN.
std::string FormatShortestScaled(double x, double scale, double back);

/// printf("%.*g") with `significant` digits; "NaN" for NaN.
std::string FormatSignificant(double x, int significant);

/// The display name of a file for messages.
inline std::string DisplayName(const std::filesystem::path& path) { return path.string(); }

/// Opens `path` for reading or throws motid::Error naming it.
void OpenForReading(const std::filesystem::path& path, std::ifstream* in);

/// The whole file as bytes, or motid::Error naming it.
std::vector<std::uint8_t> ReadFileBytes(const std::filesystem::path& path);

}  // namespace motid::internal
