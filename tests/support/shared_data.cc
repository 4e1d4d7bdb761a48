#include "motid/testing/shared_data.h"

#include <cstdlib>

namespace motid::testing {

std::optional<std::filesystem::path> SharedDir() {
  std::error_code ec;
  if (const char* shared = std::getenv("MOTID_SHARED"); shared && *shared) {
    if (std::filesystem::is_directory(shared, ec)) return std::filesystem::path(shared);
    return std::nullopt;
  }
  if (const char* source = std::getenv("MOTID_SOURCE_DIR"); source && *source) {
    const std::filesystem::path p = std::filesystem::path(source) / ".." / "shared";
    if (std::filesystem::is_directory(p, ec)) return p.lexically_normal();
  }
  return std::nullopt;
}

std::optional<std::filesystem::path> SharedPath(const std::string& relative) {
  const std::optional<std::filesystem::path> dir = SharedDir();
  if (!dir) return std::nullopt;
  std::error_code ec;
  const std::filesystem::path p = *dir / relative;
  if (!std::filesystem::exists(p, ec)) return std::nullopt;
  return p;
}

std::optional<std::filesystem::path> SharedFile(const std::string& relative) {
  const std::optional<std::filesystem::path> p = SharedPath(relative);
  std::error_code ec;
  if (!p || !std::filesystem::is_regular_file(*p, ec)) return std::nullopt;
  return p;
}

}  // namespace motid::testing
