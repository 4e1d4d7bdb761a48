// Details shared by the URDF reader and writer (and the .osim writer).
#pragma once

#include <charconv>
#include <limits>
#include <string>

namespace motid::internal {

/// Limits of this magnitude or more stand for infinity in URDF files (which cannot hold "inf").
inline constexpr double kUrdfInfinity = std::numeric_limits<double>::max();

/// The robot-level element that marks three revolute joints as one spherical joint.
inline constexpr const char* kSphericalElement = "motid_spherical";

/// The shortest decimal form of `x` that reads back to the same double.
inline std::string FormatDouble(double x) {
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, r.ptr);
}

/// Writes `content` to `path` atomically (a temporary file renamed over it); motid::Error on
/// failure. Shared by the URDF and .osim writers.
void WriteModelFile(const std::string& path, const std::string& content);

}  // namespace motid::internal
