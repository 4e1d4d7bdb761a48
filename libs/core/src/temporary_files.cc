#include "motid/core/temporary_files.h"

#include <climits>
#include <csignal>
#include <cstring>

#include <unistd.h>

#include <array>
#include <atomic>
#include <utility>

namespace motid {
namespace {

// Fixed storage, so that the signal handler reads it without allocating or locking. A slot is
// free (0), being filled or emptied by one thread (1), or holds a path (2).
constexpr int kSlots = 64;
struct Slot {
  std::atomic<int> state{0};
  char path[PATH_MAX] = {};
};
std::array<Slot, kSlots> slots;

extern "C" void OnTerminatingSignal(int sig) {
  RemoveTemporaryFiles();
  ::_exit(128 + sig);
}

}  // namespace

bool RegisterTemporaryFile(const std::filesystem::path& path) {
  const std::string& text = path.native();
  if (text.empty() || text.size() >= PATH_MAX) return false;
  for (Slot& slot : slots) {
    int expected = 0;
    if (!slot.state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(slot.path, text.c_str(), text.size() + 1);
    slot.state.store(2);
    return true;
  }
  return false;
}

void UnregisterTemporaryFile(const std::filesystem::path& path) {
  const std::string& text = path.native();
  // Only the thread that registered a path forgets it, and others only claim free slots, so a
  // held slot does not change under this comparison.
  for (Slot& slot : slots) {
    if (slot.state.load() == 2 && std::strcmp(slot.path, text.c_str()) == 0) {
      slot.state.store(0);
      return;
    }
  }
}

void RemoveTemporaryFiles() noexcept {
  for (Slot& slot : slots)
    if (slot.state.load() == 2) ::unlink(slot.path);
}

int NumTemporaryFiles() {
  int n = 0;
  for (const Slot& slot : slots) n += slot.state.load() == 2 ? 1 : 0;
  return n;
}

TemporaryFileGuard::TemporaryFileGuard(std::filesystem::path path) : path_(std::move(path)) {
  RegisterTemporaryFile(path_);
}

TemporaryFileGuard::~TemporaryFileGuard() { UnregisterTemporaryFile(path_); }

void InstallSignalHandlers() {
  struct sigaction action {};
  action.sa_handler = OnTerminatingSignal;
  sigemptyset(&action.sa_mask);
  for (int sig : {SIGINT, SIGTERM}) ::sigaction(sig, &action, nullptr);
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGPIPE, &ignore, nullptr);
}

}  // namespace motid
