// Helpers shared by the URDF reader tests.
#pragma once

#include <string>

#include "motid/core/error.h"
#include "motid/model/urdf.h"

namespace motid::testing {

/// The error message of ParseUrdfModel(xml, "bad.urdf", options), or "" if it does not throw
/// motid::Error.
inline std::string UrdfErrorOf(const std::string& xml, const UrdfOptions& options = {}) {
  try {
    ParseUrdfModel(xml, "bad.urdf", options);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace motid::testing
