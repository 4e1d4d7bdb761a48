// Scratch folders and test input files.
#pragma once

#include <filesystem>
#include <string>

namespace motid::testing {

/// A fresh empty folder under the system's temporary folder, removed with its contents when the
/// object goes.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// Writes `contents` to `path` (test input; not atomic).
void WriteText(const std::filesystem::path& path, const std::string& contents);

}  // namespace motid::testing
