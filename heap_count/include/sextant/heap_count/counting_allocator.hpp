#pragma once
// The counting allocator (counting_allocator.cpp replaces operator new/delete
// everywhere, and on glibc also malloc/calloc/realloc/free, because Eigen and
// C code allocate with malloc). Calls are counted while at least one counter
// is armed; callers keep their own starting totals. Under AddressSanitizer
// the C functions stay the sanitizer's (it must see every block) and only
// operator new/delete are counted.
#include <cstddef>

namespace sextant::heap_count {

void arm();
void disarm();
// Totals of the calls made while armed, since the program started.
[[nodiscard]] std::size_t allocations();    // new, new[], malloc, calloc, realloc
[[nodiscard]] std::size_t deallocations();  // delete, delete[], free (of a non-null pointer)

}  // namespace sextant::heap_count
