// Replaces the global operator new of the `sextant` binary to count calls
// while a HeapCount is armed. (Test binaries take tests/support/alloc_guard.cpp's
// replacement instead: this object is only linked when HeapCount is used.)
#include "heap_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<std::size_t> g_count{0};
std::atomic<int> g_armed{0};

void* counted_new(std::size_t size) {
  if (g_armed.load(std::memory_order_relaxed) > 0) g_count.fetch_add(1, std::memory_order_relaxed);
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
  if (g_armed.load(std::memory_order_relaxed) > 0) g_count.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
