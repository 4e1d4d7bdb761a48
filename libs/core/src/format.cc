#include "motid/core/format.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace motid {

std::string FormatShortest(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, ec == std::errc() ? ptr : buffer);
}

}  // namespace motid
