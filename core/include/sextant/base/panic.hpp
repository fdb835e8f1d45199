#pragma once
// The one panic hook. An impossible state (a broken invariant, never a bad
// input: those are Status values) ends here. The board installs its handler
// (firmware: halt and report; host: print and abort; tests: record).

namespace sextant {

using PanicHandler = void (*)(const char* message, const char* file, int line);

// Installs `handler` and returns the previous one. nullptr restores the default,
// which calls std::abort().
PanicHandler set_panic_handler(PanicHandler handler);

[[noreturn]] void panic(const char* message, const char* file, int line);

}  // namespace sextant

// Checks an internal invariant in every build type (unlike assert).
#define SEXTANT_CHECK(cond)                                   \
  do {                                                        \
    if (!(cond)) ::sextant::panic(#cond, __FILE__, __LINE__); \
  } while (false)
