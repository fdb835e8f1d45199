// Placeholder until its issue lands: says so and fails.
#include <cstdio>

#include "cli_common.hpp"

namespace sextant::cli {
int cmd_run(int, char**) {
  std::fprintf(stderr, "sextant run: not built yet\n");
  return kExitFailure;
}
}  // namespace sextant::cli
