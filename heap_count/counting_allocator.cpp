// The one replacement of the global allocation functions in a binary (see
// counting_allocator.hpp). The counters are atomics: the command line may
// allocate from more than one thread while a count is armed.
#include "sextant/heap_count/counting_allocator.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<std::size_t> g_allocations{0};
std::atomic<std::size_t> g_deallocations{0};
std::atomic<int> g_armed{0};

inline void count_allocation() {
  if (g_armed.load(std::memory_order_relaxed) > 0) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
inline void count_deallocation(const void* p) {
  if (p != nullptr && g_armed.load(std::memory_order_relaxed) > 0) {
    g_deallocations.fetch_add(1, std::memory_order_relaxed);
  }
}
}  // namespace

namespace sextant::heap_count {
void arm() { g_armed.fetch_add(1); }
void disarm() { g_armed.fetch_sub(1); }
std::size_t allocations() { return g_allocations.load(); }
std::size_t deallocations() { return g_deallocations.load(); }
}  // namespace sextant::heap_count

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t size) {
  count_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  count_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  count_allocation();
  return __libc_realloc(p, size);
}
void free(void* p) {
  count_deallocation(p);
  __libc_free(p);
}
}
// With malloc and free counted, operator new/delete (which call them) must not count again.
#define SEXTANT_NEW_COUNTS_ITSELF 0
#else
#define SEXTANT_NEW_COUNTS_ITSELF 1
#endif

namespace {
void* allocate(std::size_t size) noexcept {
#if SEXTANT_NEW_COUNTS_ITSELF
  count_allocation();
#endif
  return std::malloc(size == 0 ? 1 : size);
}
void* allocate_or_fail(std::size_t size) {
  void* p = allocate(size);
  if (p == nullptr) {
#if defined(__cpp_exceptions)
    throw std::bad_alloc();
#else
    std::abort();
#endif
  }
  return p;
}
void release(void* p) noexcept {
#if SEXTANT_NEW_COUNTS_ITSELF
  count_deallocation(p);
#endif
  std::free(p);
}
}  // namespace

void* operator new(std::size_t size) { return allocate_or_fail(size); }
void* operator new[](std::size_t size) { return allocate_or_fail(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
