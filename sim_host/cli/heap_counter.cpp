// Replaces the global allocation functions of the `sextant` binary to count
// calls while a HeapCount is armed: operator new everywhere, and on glibc also
// malloc/calloc/realloc (forwarding to glibc's __libc_* entry points), since
// C code and Eigen allocate with malloc. Under AddressSanitizer the C
// functions stay the sanitizer's (it must see every block) and only operator
// new is counted. (Test binaries take tests/support/alloc_guard.cpp's
// replacement instead: this object is only linked when HeapCount is used.)
#include "heap_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<std::size_t> g_count{0};
std::atomic<int> g_armed{0};

void count() {
  if (g_armed.load(std::memory_order_relaxed) > 0) g_count.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);

void* malloc(std::size_t size) {
  count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  count();
  return __libc_realloc(p, size);
}
}
// With malloc counted, operator new (which calls it) must not count again.
#define SEXTANT_NEW_COUNTS_ITSELF 0
#else
#define SEXTANT_NEW_COUNTS_ITSELF 1
#endif

namespace {
void* counted_new(std::size_t size) {
#if SEXTANT_NEW_COUNTS_ITSELF
  count();
#endif
  void* p = std::malloc(size == 0 ? 1 : size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

namespace sextant::cli {
HeapCount::HeapCount() : start_(g_count.load()) { g_armed.fetch_add(1); }
HeapCount::~HeapCount() { g_armed.fetch_sub(1); }
std::size_t HeapCount::allocations() const { return g_count.load() - start_; }
}  // namespace sextant::cli

void* operator new(std::size_t size) { return counted_new(size); }
void* operator new[](std::size_t size) { return counted_new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
#if SEXTANT_NEW_COUNTS_ITSELF
  count();
#endif
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
