// The command line's view of the counting allocator (heap_count/), which the
// tests' allocation guard shares.
#include "heap_counter.hpp"

#include "sextant/heap_count/counting_allocator.hpp"

namespace sextant::cli {
HeapCount::HeapCount() : start_(heap_count::allocations()) { heap_count::arm(); }
HeapCount::~HeapCount() { heap_count::disarm(); }
std::size_t HeapCount::allocations() const { return heap_count::allocations() - start_; }
}  // namespace sextant::cli
