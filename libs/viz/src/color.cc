#include "motid/viz/color.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

namespace motid {

Color SeriesColor(int index) {
  static constexpr std::array<Color, 10> kPalette = {{
      {31, 97, 176},    // blue
      {232, 118, 0},    // orange
      {35, 145, 60},    // green
      {205, 38, 38},    // red
      {128, 78, 180},   // purple
      {140, 86, 62},    // brown
      {220, 90, 170},   // pink
      {100, 100, 100},  // grey
      {165, 160, 20},   // olive
      {0, 160, 185},    // teal
  }};
  const long i = std::labs(static_cast<long>(index));
  const Color base = kPalette[i % kPalette.size()];
  switch ((i / kPalette.size()) % 3) {
    case 1:
      return Mix(base, kColorBlack, 0.35);
    case 2:
      return Mix(base, kColorWhite, 0.4);
    default:
      return base;
  }
}

Color Mix(const Color& a, const Color& b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  auto channel = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround((1.0 - t) * x + t * y));
  };
  return {channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
}

}  // namespace motid
