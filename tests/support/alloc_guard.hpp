#pragma once
// A scoped allocation guard (docs/architecture.md, "Rules of the house"):
// while a guard is alive, every call of the replaced global operator
// new/delete and malloc/free/calloc/realloc is counted (by the counting
// allocator of heap_count/, which the command line's heap count shares).
// Tests wrap each planning call in one and check the count is zero. Linked
// into every test binary.
#include <cstddef>

namespace sextant::test {

class AllocationGuard {
 public:
  AllocationGuard();
  ~AllocationGuard();
  AllocationGuard(const AllocationGuard&) = delete;
  AllocationGuard& operator=(const AllocationGuard&) = delete;

  // Allocations (new, malloc, calloc, realloc) seen since this guard started.
  [[nodiscard]] std::size_t allocations() const;
  // Deallocations seen since this guard started.
  [[nodiscard]] std::size_t deallocations() const;

 private:
  std::size_t allocations_at_start_;
  std::size_t deallocations_at_start_;
};

// Totals since the program started counting (only while some guard is armed).
std::size_t counted_allocations();

}  // namespace sextant::test
