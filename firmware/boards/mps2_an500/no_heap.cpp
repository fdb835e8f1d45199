// The firmware image's heap guard (TinyMPC's trick): this _sbrk always fails,
// so that newlib's working one from librdimon is never linked. If anything
// pulls in malloc, malloc fails at run time and the nm check
// (tests/targets/) finds malloc and _sbrk in the image and fails the build's
// tests. When nothing allocates, --gc-sections removes this function too.
#include <cerrno>
#include <cstddef>
#include <cstdlib>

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
extern "C" void sextant_console_init() {}

// newlib's _exit (librdimon) lives in one object with the whole semihosting
// stdio, whose start-up allocates: the image ends through semihosting's
// SYS_EXIT_EXTENDED itself, which carries the exit code to qemu.
extern "C" [[noreturn]] void _exit(int code) {
  struct {
    unsigned reason;
    int code;
  } block{0x20026u, code};  // ADP_Stopped_ApplicationExit
  for (;;) {
    register int r0 __asm("r0") = 0x20;  // SYS_EXIT_EXTENDED
    register void* r1 __asm("r1") = &block;
    __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  }
}
