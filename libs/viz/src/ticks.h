// Axis tick values at round numbers, and their labels.
#pragma once

#include <string>
#include <vector>

namespace motid::internal {

/// A labelled tick. On logarithmic axes decades are labelled `mantissa`^`exponent` ("10" and "-3"
/// for 10^-3); otherwise `exponent` is empty and `mantissa` holds the whole label.
struct Tick {
  double value = 0.0;
  std::string mantissa;
  std::string exponent;
};

struct AxisTicks {
  std::vector<Tick> major;    ///< labelled, with grid lines
  std::vector<double> minor;  ///< unlabelled grid lines (logarithmic axes: 2..9 x 10^k)
};

/// The smallest step of the form {1, 2, 2.5, 5} x 10^k that splits `span` (> 0) into at most
/// `max_intervals` (>= 1) intervals.
double NiceStep(double span, int max_intervals);

/// Multiples of NiceStep(hi - lo, max_ticks - 1) within [lo, hi], lo < hi; a finer step if that
/// leaves fewer than two.
AxisTicks LinearTicks(double lo, double hi, int max_ticks);

/// Ticks of a logarithmic axis over [lo, hi], 0 < lo < hi: decades (every k-th if there are more
/// than max_ticks) with minor ticks at 2..9 when every decade is shown. Ranges holding fewer than
/// three decades get 1-2-5 values (minor ticks at the other digits) when at most max_ticks of them
/// fit and at least two lie inside; failing that, decades if there are two, else linear ticks.
AxisTicks LogTicks(double lo, double hi, int max_ticks);

/// `value` as a tick label on a linear axis with spacing `step`: fixed-point with the decimals the
/// step needs (so all labels of an axis have the same), or "2.5e6"-style for magnitudes from 1e6
/// or steps below 1e-4. Never "-0".
std::string FormatTickValue(double value, double step);

}  // namespace motid::internal
