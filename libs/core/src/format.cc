#include "motid/core/format.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "motid/core/error.h"

namespace motid {

namespace {

std::string_view Trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string FormatShortest(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, ec == std::errc() ? ptr : buffer);
}

double ParseNumber(std::string_view text, std::string_view what) {
  const std::string_view t = Trim(text);
  std::string_view digits = t;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
  if (digits.empty() || ptr != end || (ec != std::errc() && ec != std::errc::result_out_of_range))
    throw Error(std::string(what) + ": '" + std::string(t) + "' is not a number");
  if (ec == std::errc::result_out_of_range)
    throw Error(std::string(what) + ": '" + std::string(t) + "' is out of the range of a double");
  if (!std::isfinite(value))
    throw Error(std::string(what) + ": '" + std::string(t) + "' is not a finite number");
  return value;
}

std::vector<double> ParseNumbers(std::string_view text, std::string_view what) {
  std::vector<double> values;
  if (Trim(text).empty()) return values;
  std::size_t start = 0;
  for (int item = 0;; ++item) {
    const std::size_t comma = text.find(',', start);
    const std::string_view part = text.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    values.push_back(ParseNumber(part, std::string(what) + " item " + std::to_string(item + 1)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return values;
}

}  // namespace motid
