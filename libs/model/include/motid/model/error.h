// The exception type motid throws at I/O and API boundaries.
#pragma once

#include <stdexcept>
#include <string>

namespace motid {

/// Thrown on invalid user input (files, configurations, model definitions). The message names the
/// file, line, element or field at fault.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace motid
