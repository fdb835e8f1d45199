// The firmware image's heap guard (TinyMPC's trick): this _sbrk always fails,
// so that newlib's working one from librdimon is never linked. If anything
// pulls in malloc, malloc fails at run time and the nm check
// (tests/targets/) finds malloc and _sbrk in the image and fails the build's
// tests. When nothing allocates, --gc-sections removes this function too.
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "semihost.hpp"

extern "C" void* _sbrk(std::ptrdiff_t) {
  errno = ENOMEM;
  return reinterpret_cast<void*>(-1);
}

// Classes with virtual destructors (the HAL's interfaces) come with a
// "deleting destructor" that calls operator delete; libstdc++'s would pull in
// free() and with it the whole allocator. Nothing in the image is ever
// allocated, so nothing can be deleted: reaching these is a broken invariant.
void operator delete(void*) noexcept { __builtin_trap(); }
void operator delete(void*, std::size_t) noexcept { __builtin_trap(); }

// newlib's abort() raises SIGABRT through its signal table, which is
// allocated with malloc on first use. The board has no signals: abort ends
// the program with the conventional status (128 + SIGABRT).
extern "C" void abort() { std::_Exit(134); }

// The firmware image has no stdio console (newlib's stdio allocates its FILE
// buffers); it writes debug text with semihosting SYS_WRITE0 directly.
// Instead, start-up paints the stack's reserve so that _exit can report the
// deepest the stack went (the size report's "stack used").
extern "C" {
extern std::uint32_t __heap_limit;  // bottom of the stack's reserve (linker script)
extern std::uint32_t __stack_top;
}

namespace {
constexpr std::uint32_t kPaint = 0xDEADBEEFu;

using sextant::board::debug_write;
using sextant::board::debug_write_number;

void report_stack_use() {
  const std::uint32_t* p = &__heap_limit;
  while (p < &__stack_top && *p == kPaint) ++p;
  const auto reserve = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__stack_top) -
                                                  reinterpret_cast<std::uintptr_t>(&__heap_limit));
  const auto used =
      static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__stack_top) - reinterpret_cast<std::uintptr_t>(p));
  debug_write("mps2-an500: stack used ");
  debug_write_number(used);
  debug_write(" of ");
  debug_write_number(reserve);
  debug_write(" bytes\n");
}
}  // namespace

extern "C" void sextant_console_init() {
  // Paint up to a little below the current stack pointer (this frame).
  std::uint32_t here = 0;
  volatile std::uint32_t* p = &__heap_limit;
  while (reinterpret_cast<std::uintptr_t>(p) + 64 < reinterpret_cast<std::uintptr_t>(&here)) *p++ = kPaint;
}

// newlib's _exit (librdimon) lives in one object with the whole semihosting
// stdio, whose start-up allocates: the image ends through semihosting's
// SYS_EXIT_EXTENDED itself, which carries the exit code to qemu.
extern "C" [[noreturn]] void _exit(int code) {
  struct {
    unsigned reason;
    int code;
  } block{0x20026u, code};  // ADP_Stopped_ApplicationExit
  report_stack_use();
  for (;;) sextant::board::semihost(sextant::board::kSysExitExtended, &block);
}
