#pragma once
// Semihosting on the mps2-an500 board (ARM's "bkpt 0xAB" convention), for
// the code that must write to the debug console or talk to qemu without
// newlib's stdio, whose start-up allocates its FILE buffers: the firmware
// image's panic and exit paths, and the bare calibration binaries.
#include <cstdint>

namespace sextant::board {

// The operations used on this board (ARM's semihosting specification).
inline constexpr int kSysWrite0 = 0x04;        // write a NUL-terminated string
inline constexpr int kSysGetCmdline = 0x15;    // the command line (qemu's -append)
inline constexpr int kSysExitExtended = 0x20;  // exit with a status qemu passes on

// One call: operation in r0, the parameter block's address in r1, the
// result back in r0. Some operations write into the block (SYS_GET_CMDLINE
// fills in its length); the memory clobber makes the compiler reread it.
inline int semihost(int operation, const void* block) {
  register int r0 __asm("r0") = operation;
  register const void* r1 __asm("r1") = block;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

inline void debug_write(const char* text) { semihost(kSysWrite0, text); }

// A number in decimal, without printf.
inline void debug_write_number(std::uint64_t n) {
  char digits[21];  // 2^64 - 1 has 20 digits
  int i = 20;
  digits[i] = '\0';
  do {
    digits[--i] = static_cast<char>('0' + n % 10);
    n /= 10;
  } while (n != 0 && i > 0);
  debug_write(digits + i);
}

}  // namespace sextant::board
