#pragma once
// The `sextant` command line (docs/cli.md is the contract).
// Each subcommand lives in its own cmd_*.cpp and is listed in commands.cpp.
#include <span>
#include <string_view>

namespace sextant::cli {

// Exit codes of the contract.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // anything else
inline constexpr int kExitUsage = 2;     // unknown flag, value out of range
inline constexpr int kExitBadInput = 3;  // bad input file (the message names file, line and field)

// argv[0] is the subcommand's name.
using CommandFn = int (*)(int argc, char** argv);

struct Command {
  std::string_view name;
  std::string_view summary;
  CommandFn run;
};

std::span<const Command> commands();

}  // namespace sextant::cli
