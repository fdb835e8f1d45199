// The command line's heap count (`sextant plan`'s "heap_allocations") and the
// tests' allocation guard read the same counting allocator: one binary uses
// both, so a second replacement of malloc or operator new would not link, and
// the two must agree on what they saw.
#include <doctest/doctest.h>

#include <cstdlib>
#include <memory>

#include "alloc_guard.hpp"
#include "heap_counter.hpp"

namespace {

// Out of line and through a volatile pointer, so that the compiler cannot
// drop the allocation (new/delete pairs may be elided).
void* volatile g_sink = nullptr;

[[gnu::noinline]] void allocate_with_new() {
  int* p = new int(7);
  g_sink = p;
  delete static_cast<int*>(g_sink);
}

[[gnu::noinline]] void allocate_with_malloc() {
  g_sink = std::malloc(24);
  std::free(g_sink);
}

}  // namespace

TEST_CASE("the CLI's heap count and the tests' allocation guard count the same allocations") {
  const sextant::test::AllocationGuard guard;
  const sextant::cli::HeapCount count;
  allocate_with_new();
  allocate_with_malloc();
  CHECK(count.allocations() == guard.allocations());
#if defined(__SANITIZE_ADDRESS__)
  CHECK(guard.allocations() >= 1);  // the sanitizer keeps malloc: only new is counted
#else
  CHECK(guard.allocations() >= 2);
#endif
  CHECK(guard.deallocations() >= 1);
}

TEST_CASE("nothing is counted while neither is armed") {
  const std::size_t before = sextant::test::counted_allocations();
  allocate_with_new();
  allocate_with_malloc();
  CHECK(sextant::test::counted_allocations() == before);
}

TEST_CASE("a heap count sees nothing when no allocation happens") {
  const sextant::cli::HeapCount count;
  volatile int x = 0;
  x = x + 1;
  CHECK(count.allocations() == 0);
}
