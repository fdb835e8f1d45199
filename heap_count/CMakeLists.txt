# heap_count/: the one replacement of the global allocation functions, which
# counts heap use while armed. The command line's "heap_allocations"
# (sim_host/cli/heap_counter.hpp) and the tests' allocation guard
# (tests/support/alloc_guard.hpp) both read it; a binary that links both links
# this library once. Never linked into core/, firmware/ or a firmware image.
add_library(sextant_heap_count STATIC counting_allocator.cpp)
target_include_directories(sextant_heap_count PUBLIC include)
target_link_libraries(sextant_heap_count PRIVATE sextant_warnings)
