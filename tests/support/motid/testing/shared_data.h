// The shared datasets (../shared next to the project, or MOTID_SHARED) for tests that skip
// with a message when they are absent.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace motid::testing {

/// `relative` inside the shared folder (MOTID_SHARED, else MOTID_SOURCE_DIR/../shared, which
/// ctest sets), if it exists.
inline std::optional<std::filesystem::path> SharedPath(const std::string& relative) {
  std::filesystem::path dir;
  if (const char* shared = std::getenv("MOTID_SHARED"); shared && *shared)
    dir = shared;
  else if (const char* source = std::getenv("MOTID_SOURCE_DIR"); source && *source)
    dir = std::filesystem::path(source) / ".." / "shared";
  else
    return std::nullopt;
  std::error_code ec;
  const std::filesystem::path p = dir / relative;
  if (!std::filesystem::exists(p, ec)) return std::nullopt;
  return p;
}

}  // namespace motid::testing
