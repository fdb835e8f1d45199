// Placeholder until its issue lands: says so and fails.
#include <cstdio>

#include "cli_common.hpp"

namespace sextant::cli {
int bench_sparse(int, char**) {
  std::fprintf(stderr, "sextant bench sparse: not built yet\n");
  return kExitFailure;
}
}  // namespace sextant::cli
