// The firmware image's heap guard (TinyMPC's trick): this _sbrk always fails,
// so that newlib's working one from librdimon is never linked. If anything
// pulls in malloc, malloc fails at run time and the nm check
// (tests/targets/) finds malloc and _sbrk in the image and fails the build's
// tests. When nothing allocates, --gc-sections removes this function too.
#include <cerrno>
#include <cstddef>

extern "C" void* _sbrk(std::ptrdiff_t) {
  errno = ENOMEM;
  return reinterpret_cast<void*>(-1);
}
