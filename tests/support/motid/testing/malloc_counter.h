// Counts heap allocations made by this thread while a MallocCounter is alive (tests of the
// "no allocation in hot paths" rule). Unavailable under sanitizers, which own malloc.
#pragma once

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MOTID_MALLOC_COUNTER_AVAILABLE 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MOTID_MALLOC_COUNTER_AVAILABLE 0
#endif
#endif
#ifndef MOTID_MALLOC_COUNTER_AVAILABLE
#define MOTID_MALLOC_COUNTER_AVAILABLE 1
#endif

namespace motid::testing {

class MallocCounter {
 public:
  MallocCounter();
  ~MallocCounter();
  MallocCounter(const MallocCounter&) = delete;
  MallocCounter& operator=(const MallocCounter&) = delete;
  /// Allocations (malloc, calloc, realloc, operator new) since construction, on this thread.
  long count() const;

 private:
  long start_;
};

}  // namespace motid::testing
