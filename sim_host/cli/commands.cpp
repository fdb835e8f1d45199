// The table of subcommands. One line per subcommand; each is defined in its
// own cmd_*.cpp.
#include <array>

#include "command.hpp"

namespace sextant::cli {

int cmd_random_pomdp(int argc, char** argv);
int cmd_exact(int argc, char** argv);
int cmd_plan(int argc, char** argv);
int cmd_run(int argc, char** argv);
int cmd_pil(int argc, char** argv);
int cmd_deploy(int argc, char** argv);
int cmd_bench(int argc, char** argv);
int cmd_problems(int argc, char** argv);

std::span<const Command> commands() {
  static const std::array<Command, 8> table = {{
      {"random-pomdp", "write a seeded random POMDP in Cassandra .POMDP format", cmd_random_pomdp},
      {"exact", "plan exactly on a discrete POMDP (full or adaptive topology)", cmd_exact},
      {"problems", "the problems plan, run and pil know (--problem NAME)", cmd_problems},
      {"plan", "one planning session with particle beliefs (sparse sampling)", cmd_plan},
      {"run", "the closed-loop beacon mission in the host simulator", cmd_run},
      {"pil", "the mission with the firmware under emulation (processor in the loop)", cmd_pil},
      {"deploy", "greedy sensor deployment in a conservative information space", cmd_deploy},
      {"bench", "benchmarks: exact | sparse | deploy", cmd_bench},
  }};
  return table;
}

}  // namespace sextant::cli
