// The one registry of temporary files being written (WriteFileAtomically, the video writer), so
// that an interrupted command leaves none behind: the signal handlers the `motid` command installs
// remove every registered file before the process exits.
#pragma once

#include <filesystem>

namespace motid {

/// Registers `path` (a temporary file about to be created) for removal on SIGINT or SIGTERM.
/// Returns false, and the file is simply not covered, when the registry is full (64 files at a
/// time) or the path is longer than PATH_MAX. Thread-safe.
bool RegisterTemporaryFile(const std::filesystem::path& path);

/// Forgets `path` (renamed into place or removed by its writer). Thread-safe.
void UnregisterTemporaryFile(const std::filesystem::path& path);

/// Removes every registered file (unlink). Async-signal-safe: called from the signal handlers.
void RemoveTemporaryFiles() noexcept;

/// The number of files registered now (for tests).
int NumTemporaryFiles();

/// Registers a file for its lifetime.
class TemporaryFileGuard {
 public:
  explicit TemporaryFileGuard(std::filesystem::path path);
  ~TemporaryFileGuard();
  TemporaryFileGuard(const TemporaryFileGuard&) = delete;
  TemporaryFileGuard& operator=(const TemporaryFileGuard&) = delete;

 private:
  std::filesystem::path path_;
};

/// What a command-line program installs once at start: SIGINT and SIGTERM remove the registered
/// temporary files and exit with status 128 + the signal number; SIGPIPE is ignored, so a closed
/// stdout (`motid eval ... | head`) makes writes to it fail instead of killing the process before
/// its files are written.
void InstallSignalHandlers();

}  // namespace motid
