#pragma once
// Counts heap allocations (calls of the global operator new, and on glibc of
// malloc/calloc/realloc, as the counting allocator of heap_count/ sees them)
// while a HeapCount is alive, so that `sextant plan` can report
// "heap_allocations" during planning. The unit tests prove the no-heap rule
// with tests/support/alloc_guard.hpp, on the same allocator; this is the
// command line's report of the same fact.
#include <cstddef>

namespace sextant::cli {

class HeapCount {
 public:
  HeapCount();
  ~HeapCount();
  HeapCount(const HeapCount&) = delete;
  HeapCount& operator=(const HeapCount&) = delete;
  [[nodiscard]] std::size_t allocations() const;

 private:
  std::size_t start_;
};

}  // namespace sextant::cli
