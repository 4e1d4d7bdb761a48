#include "motid/testing/malloc_counter.h"

#if MOTID_MALLOC_COUNTER_AVAILABLE
#include <cstddef>
#include <cstdlib>
#include <new>

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);

namespace {
thread_local long g_allocations = 0;
}

// Interpose the C allocator: Eigen and the standard library both end up here.
extern "C" void* malloc(std::size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t a, std::size_t b) {
  ++g_allocations;
  return __libc_calloc(a, b);
}
extern "C" void* realloc(void* p, std::size_t n) {
  ++g_allocations;
  return __libc_realloc(p, n);
}

namespace motid::testing {
MallocCounter::MallocCounter() : start_(g_allocations) {}
MallocCounter::~MallocCounter() = default;
long MallocCounter::count() const { return g_allocations - start_; }
}  // namespace motid::testing
#else
namespace motid::testing {
MallocCounter::MallocCounter() : start_(0) {}
MallocCounter::~MallocCounter() = default;
long MallocCounter::count() const { return 0; }
}  // namespace motid::testing
#endif
