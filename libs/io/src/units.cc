#include "motid/io/units.h"

#include <cctype>
#include <string>

namespace motid {

std::optional<LengthUnit> ParseLengthUnit(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
    text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
    text.remove_suffix(1);
  std::string s;
  for (char c : text) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "m" || s == "metre" || s == "metres" || s == "meter" || s == "meters")
    return LengthUnit::kMetre;
  if (s == "cm" || s == "centimetre" || s == "centimetres" || s == "centimeter" ||
      s == "centimeters")
    return LengthUnit::kCentimetre;
  if (s == "mm" || s == "millimetre" || s == "millimetres" || s == "millimeter" ||
      s == "millimeters")
    return LengthUnit::kMillimetre;
  return std::nullopt;
}

std::string_view ToString(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMetre:
      return "m";
    case LengthUnit::kCentimetre:
      return "cm";
    case LengthUnit::kMillimetre:
      return "mm";
  }
  return "m";
}

std::string_view ToString(AngleUnit unit) { return unit == AngleUnit::kDegree ? "deg" : "rad"; }

double MetresPer(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMetre:
      return 1.0;
    case LengthUnit::kCentimetre:
      return 0.01;
    case LengthUnit::kMillimetre:
      return 0.001;
  }
  return 1.0;
}

double LengthScale(LengthUnit from, LengthUnit to) {
  if (from == to) return 1.0;
  // Exact factors of ten rather than a ratio of rounded decimals.
  auto exponent = [](LengthUnit u) {
    return u == LengthUnit::kMetre ? 0 : (u == LengthUnit::kCentimetre ? 2 : 3);
  };
  const int d = exponent(to) - exponent(from);
  double f = 1.0;
  for (int i = 0; i < (d < 0 ? -d : d); ++i) f *= 10.0;
  return d < 0 ? 1.0 / f : f;
}

double AngleScale(AngleUnit from, AngleUnit to) {
  if (from == to) return 1.0;
  return from == AngleUnit::kDegree ? kDegToRad : kRadToDeg;
}

}  // namespace motid
