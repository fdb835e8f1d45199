// Placeholder until its issue lands: says so and fails.
#include <cstdio>

#include "cli_common.hpp"

namespace sextant::cli {
int cmd_pil(int, char**) {
  std::fprintf(stderr, "sextant pil: not built yet\n");
  return kExitFailure;
}
}  // namespace sextant::cli
