#include "test_data.h"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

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

std::optional<std::filesystem::path> SharedFile(const std::string& relative) {
  const std::optional<std::filesystem::path> dir = SharedDir();
  if (!dir) return std::nullopt;
  std::error_code ec;
  const std::filesystem::path p = *dir / relative;
  if (!std::filesystem::is_regular_file(p, ec)) return std::nullopt;
  return p;
}

ScratchDir::ScratchDir() {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("motid_io_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void WriteText(const std::filesystem::path& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary);
  out << contents;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace motid::testing
