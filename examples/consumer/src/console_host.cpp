// The host's console: standard output.
#include <cstdio>

#include "console.hpp"

namespace consumer {
void console_write(const char* text) { std::fputs(text, stdout); }
}  // namespace consumer
