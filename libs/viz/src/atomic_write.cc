#include "atomic_write.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "motid/core/error.h"

namespace motid::internal {

std::filesystem::path TemporarySibling(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  std::string name = ".";
  name.append(path.stem().string())
      .append(".tmp-")
      .append(std::to_string(::getpid()))
      .append("-")
      .append(std::to_string(counter.fetch_add(1)))
      .append(path.extension().string());
  return folder / name;
}

void ReplaceFile(const std::filesystem::path& from, const std::filesystem::path& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    const std::string cause = std::strerror(errno);
    std::error_code ignored;
    std::filesystem::remove(from, ignored);
    throw Error(to.string() + ": cannot replace the file: " + cause);
  }
}

void WriteBytesAtomically(const std::filesystem::path& path, std::string_view bytes) {
  if (path.empty()) throw Error("cannot write a file with an empty path");
  if (path.has_parent_path() && !std::filesystem::is_directory(path.parent_path()))
    throw Error(path.string() + ": the folder '" + path.parent_path().string() +
                "' does not exist");
  const std::filesystem::path tmp = TemporarySibling(path);
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(path.string() + ": cannot create '" + tmp.string() + "'");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw Error(path.string() + ": writing '" + tmp.string() + "' failed (disk full?)");
  }
  ReplaceFile(tmp, path);
}

}  // namespace motid::internal
