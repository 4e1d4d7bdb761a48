// Colours for plots and renderings.
#pragma once

#include <cstdint>

namespace motid {

/// An sRGB colour with 8 bits per channel.
struct Color {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;

  friend bool operator==(const Color&, const Color&) = default;
};

inline constexpr Color kColorWhite{255, 255, 255};
inline constexpr Color kColorBlack{0, 0, 0};

/// The `index`-th colour of a palette of 10 distinct colours for data series (blue, orange, green,
/// red, purple, brown, pink, grey, olive, teal). Indices 10-19 give darker and 20-29 lighter
/// variants, then the palette repeats. Negative indices count as their absolute value.
Color SeriesColor(int index);

/// The blend (1 - t) a + t b per channel, t clamped to [0, 1].
Color Mix(const Color& a, const Color& b, double t);

}  // namespace motid
