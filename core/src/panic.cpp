#include "sextant/base/panic.hpp"

#include <cstdlib>

namespace sextant {
namespace {
PanicHandler g_handler = nullptr;
}

PanicHandler set_panic_handler(PanicHandler handler) {
  PanicHandler previous = g_handler;
  g_handler = handler;
  return previous;
}

void panic(const char* message, const char* file, int line) {
  if (g_handler != nullptr) g_handler(message, file, line);
  // A handler must not return; if it does, stop here all the same.
  std::abort();
}

}  // namespace sextant
