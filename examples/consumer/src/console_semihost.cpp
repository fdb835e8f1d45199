// The Cortex-M7 image's console: semihosting SYS_WRITE0, which qemu prints
// on its standard output. Straight to the debugger, without newlib's stdio
// (which allocates its buffers).
#include "console.hpp"

namespace consumer {
void console_write(const char* text) {
  register int r0 __asm("r0") = 0x04;  // SYS_WRITE0
  register const char* r1 __asm("r1") = text;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
}
}  // namespace consumer
