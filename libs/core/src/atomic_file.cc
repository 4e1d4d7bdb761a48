#include "motid/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>

#include "motid/core/error.h"
#include "motid/core/temporary_files.h"

namespace motid {
namespace {

std::string ErrnoText() { return std::strerror(errno); }

// Forgets a registered temporary file when the writer is done with it, however it ends.
struct ForgetOnExit {
  const std::filesystem::path& path;
  ~ForgetOnExit() { UnregisterTemporaryFile(path); }
};

// Creates a fresh file next to `path` and returns its descriptor; the name goes to `tmp`, which is
// registered (temporary_files.h) until the caller forgets it.
int CreateTemporary(const std::filesystem::path& path, std::filesystem::path* tmp) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  for (int attempt = 0; attempt < 100; ++attempt) {
    *tmp = TemporarySibling(path);
    // Registered before it exists, so that an interrupt at any point removes it.
    RegisterTemporaryFile(*tmp);
    // 0666 lets the umask decide the final permissions, as for an ordinary new file.
    const int fd = ::open(tmp->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    UnregisterTemporaryFile(*tmp);
    if (errno != EEXIST)
      throw ComputationError(path.string() + ": cannot create a temporary file in '" +
                             dir.string() + "': " + ErrnoText());
  }
  throw ComputationError(path.string() + ": cannot find a free temporary file name in '" +
                         dir.string() + "'");
}

}  // namespace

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
    const std::string cause = ErrnoText();
    ::unlink(from.c_str());
    throw ComputationError(to.string() + ": cannot replace the file: " + cause);
  }
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  if (path.empty()) throw Error("cannot write a file with an empty path");
  if (path.filename().empty()) throw Error(path.string() + ": not a file name");
  std::filesystem::path tmp;
  const int fd = CreateTemporary(path, &tmp);
  const ForgetOnExit forget{tmp};
  auto fail = [&](const std::string& what) {
    const std::string cause = ErrnoText();
    ::close(fd);
    ::unlink(tmp.c_str());
    throw ComputationError(path.string() + ": " + what + ": " + cause);
  };
  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("fsync failed");
  if (::close(fd) != 0) {
    const std::string cause = ErrnoText();
    ::unlink(tmp.c_str());
    throw ComputationError(path.string() + ": close failed: " + cause);
  }
  ReplaceFile(tmp, path);
}

void WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write) {
  std::ostringstream out;
  write(out);
  if (!out) throw ComputationError(path.string() + ": formatting the contents failed");
  WriteFileAtomically(path, out.view());
}

}  // namespace motid
