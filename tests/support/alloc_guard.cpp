// The tests' view of the counting allocator (heap_count/): the one
// replacement of the allocation functions, shared with the command line's
// heap count, so that a test binary may use both.
#include "alloc_guard.hpp"

#include "sextant/heap_count/counting_allocator.hpp"

namespace sextant::test {

AllocationGuard::AllocationGuard()
    : allocations_at_start_(heap_count::allocations()), deallocations_at_start_(heap_count::deallocations()) {
  heap_count::arm();
}
AllocationGuard::~AllocationGuard() { heap_count::disarm(); }
std::size_t AllocationGuard::allocations() const { return heap_count::allocations() - allocations_at_start_; }
std::size_t AllocationGuard::deallocations() const { return heap_count::deallocations() - deallocations_at_start_; }
std::size_t counted_allocations() { return heap_count::allocations(); }

}  // namespace sextant::test
