// Numbers in text outputs (reports, progress lines, CSV cells): the shortest decimal text that
// reads back to the same double.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace motid {

/// The shortest round-trip text of x (std::to_chars); "nan", "inf", "-inf" for non-finite values.
std::string FormatShortest(double x);

/// Parses a decimal floating-point number (finite; optional leading '+'; blanks around it are
/// allowed). Throws motid::Error "<what>: '<text>' is not a number" (or out of range, not finite).
/// @param what  the option or field named in the error, e.g. "--q" or "config.yaml:3: q".
double ParseNumber(std::string_view text, std::string_view what);

/// Parses a comma-separated list of numbers ("0.1,-2,3e-2"; blanks around items are allowed; an
/// empty text is an empty list). Errors name the item: "<what> item 2: 'x' is not a number".
std::vector<double> ParseNumbers(std::string_view text, std::string_view what);

}  // namespace motid
