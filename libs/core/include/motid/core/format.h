// Numbers in text outputs (reports, progress lines, CSV cells): the shortest decimal text that
// reads back to the same double.
#pragma once

#include <string>

namespace motid {

/// The shortest round-trip text of x (std::to_chars); "nan", "inf", "-inf" for non-finite values.
std::string FormatShortest(double x);

}  // namespace motid
