// Details shared by the URDF reader and writer (and the .osim writer).
#pragma once

#include <charconv>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "motid/model/urdf.h"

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

/// The folders searched for package:// URIs: options.package_paths, then (unless
/// use_ros_package_path is false) MOTID_PACKAGE_PATH, ROS_PACKAGE_PATH and AMENT_PREFIX_PATH.
std::vector<std::string> PackageSearchPath(const UrdfOptions& options);

/// The folder of ROS package `package`: for each search folder `dir` in order, `dir/package`,
/// `dir` itself when so named, `dir/share/package`; then a depth-first crawl below each folder
/// for a package (package.xml) of that name. nullopt if none.
std::optional<std::string> FindPackageFolder(const std::string& package,
                                             const std::vector<std::string>& dirs);

/// The text of the URDF file at `path`; motid::Error for a folder, an unreadable, empty or
/// binary file.
std::string ReadUrdfText(const std::string& path);

/// Throws motid::Error naming `display_name` if `text` is empty (blank) or holds a NUL byte.
void CheckUrdfText(const std::string& text, const std::string& display_name);
/// Throws motid::Error unless `text` is free of NUL bytes and well-formed UTF-8: TinyXML reads a
/// UTF-8 sequence by its lead byte and runs past the end of a broken one. `kind` names what the
/// file should be in the message ("a URDF file", "an .osim file").
void CheckXmlEncoding(const std::string& text, const std::string& display_name,
                      const std::string& kind);

}  // namespace motid::internal
