#include "ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace motid::internal {
namespace {

// Digits after the decimal point needed to write multiples of `step` exactly (up to 12).
int DecimalsFor(double step) {
  for (int d = 0; d < 12; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) return d;
  }
  return 12;
}

std::string Fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

}  // namespace

double NiceStep(double span, int max_intervals) {
  const double raw = span / std::max(1, max_intervals);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * decade >= raw * (1.0 - 1e-9)) return m * decade;
  return 10.0 * decade;
}

std::string FormatTickValue(double value, double step) {
  if (std::abs(value) < 1e-9 * step) value = 0.0;  // no "-0.0" from rounding
  const double magnitude = std::abs(value);
  if (magnitude > 0.0 && (magnitude >= 1e6 || step < 1e-4)) {
    const int exponent = static_cast<int>(std::floor(std::log10(magnitude) + 1e-9));
    const double mantissa = value / std::pow(10.0, exponent);
    const int decimals = std::min(6, DecimalsFor(step / std::pow(10.0, exponent)));
    std::string text = Fixed(mantissa, decimals);
    if (text.find('.') != std::string::npos) {
      text.erase(text.find_last_not_of('0') + 1);
      if (text.back() == '.') text.pop_back();
    }
    return text + "e" + std::to_string(exponent);
  }
  return Fixed(value, magnitude == 0.0 && step < 1e-4 ? 0 : DecimalsFor(step));
}

AxisTicks LinearTicks(double lo, double hi, int max_ticks) {
  AxisTicks ticks;
  // A coarse step may leave a single multiple inside the range; refine until there are two.
  for (int intervals = std::max(1, max_ticks - 1); intervals <= 64; ++intervals) {
    const double step = NiceStep(hi - lo, intervals);
    const double first = std::ceil(lo / step - 1e-9);
    const double last = std::floor(hi / step + 1e-9);
    if (last - first < 1.0 && intervals < 64) continue;
    for (double k = first; k <= last; k += 1.0) {
      const double value = k == 0.0 ? 0.0 : k * step;
      ticks.major.push_back({value, FormatTickValue(value, step), {}});
    }
    break;
  }
  return ticks;
}

AxisTicks LogTicks(double lo, double hi, int max_ticks) {
  AxisTicks ticks;
  max_ticks = std::max(2, max_ticks);
  const int e0 = static_cast<int>(std::ceil(std::log10(lo) - 1e-9));
  const int e1 = static_cast<int>(std::floor(std::log10(hi) + 1e-9));
  const int decades = e1 - e0 + 1;
  if (decades < 3) {
    // Up to three decades: 1-2-5 values, labelled as plain numbers, if they fit.
    for (int e = e0 - 1; e <= e1; ++e)
      for (const double m : {1.0, 2.0, 5.0}) {
        const double value = m * std::pow(10.0, e);
        if (value >= lo * (1.0 - 1e-12) && value <= hi * (1.0 + 1e-12))
          ticks.major.push_back({value, FormatTickValue(value, std::pow(10.0, e)), {}});
      }
    const int n = static_cast<int>(ticks.major.size());
    if (n >= 2 && n <= max_ticks) {
      for (int e = e0 - 1; e <= e1; ++e)
        for (const double m : {3.0, 4.0, 6.0, 7.0, 8.0, 9.0}) {
          const double value = m * std::pow(10.0, e);
          if (value >= lo && value <= hi) ticks.minor.push_back(value);
        }
      return ticks;
    }
    ticks.major.clear();
    if (decades < 2) return LinearTicks(lo, hi, max_ticks);
  }
  const int every = (decades + max_ticks - 1) / max_ticks;
  // Anchor the shown decades at multiples of `every` so that they read 10^0, 10^3, ...
  const int start = static_cast<int>(std::ceil(static_cast<double>(e0) / every)) * every;
  for (int e = start; e <= e1; e += every)
    ticks.major.push_back({std::pow(10.0, e), "10", std::to_string(e)});
  if (every == 1) {
    for (int e = e0 - 1; e <= e1; ++e)
      for (int m = 2; m <= 9; ++m) {
        const double value = m * std::pow(10.0, e);
        if (value >= lo && value <= hi) ticks.minor.push_back(value);
      }
  }
  return ticks;
}

}  // namespace motid::internal
