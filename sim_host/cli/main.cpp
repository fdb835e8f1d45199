// `sextant SUBCOMMAND [options]`: dispatches to one subcommand.
#include <cstdio>
#include <cstring>
#include <string_view>

#include "command.hpp"

namespace {

void print_usage(std::FILE* out) {
  std::fprintf(out,
               "Sextant: online POMDP planning with adaptive observation topologies.\n\n"
               "Usage: sextant SUBCOMMAND [options]    (sextant SUBCOMMAND --help for its options)\n\n"
               "Subcommands:\n");
  for (const auto& c : sextant::cli::commands()) {
    std::fprintf(out, "  %-14.*s %.*s\n", static_cast<int>(c.name.size()), c.name.data(),
                 static_cast<int>(c.summary.size()), c.summary.data());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return sextant::cli::kExitUsage;
  }
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(stdout);
    return sextant::cli::kExitOk;
  }
  for (const auto& c : sextant::cli::commands()) {
    if (c.name == name) return c.run(argc - 1, argv + 1);
  }
  std::fprintf(stderr, "sextant: unknown subcommand '%s' (try 'sextant --help')\n", argv[1]);
  return sextant::cli::kExitUsage;
}
