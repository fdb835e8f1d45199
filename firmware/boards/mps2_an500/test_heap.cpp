// Heap of the unit-test binaries only: doctest itself allocates (strings,
// registries). The region runs from the end of .bss to the stack's reserve
// (linker script). Code under test is still checked for heap use by the
// AllocationGuard (operator new), and the firmware image links no_heap.cpp.
#include <cerrno>
#include <cstddef>
#include <cstdint>

extern "C" {
void initialise_monitor_handles();
// Test binaries print through newlib's stdio on the semihosting console.
void sextant_console_init() { initialise_monitor_handles(); }

extern std::uint8_t __heap_start;
extern std::uint8_t __heap_limit;

void* _sbrk(std::ptrdiff_t increment) {
  static std::uint8_t* brk = &__heap_start;
  if (increment > &__heap_limit - brk || brk + increment < &__heap_start) {
    errno = ENOMEM;
    return reinterpret_cast<void*>(-1);
  }
  std::uint8_t* previous = brk;
  brk += increment;
  return previous;
}
}
