// `sextant plan`: one planning session with particle beliefs from a problem's
// initial belief (the beacon scenario's, or a Cassandra file's b0), by the
// planner named on the command line (docs/cli.md). The problems are listed
// in problems.cpp, the planners in planning/sparse_planners.cpp.
#include "cli_common.hpp"
#include "problems.hpp"
#include "sparse_cli.hpp"

namespace sextant::cli {

int cmd_plan(int argc, char** argv) {
  CLI::App app{"One planning session with particle beliefs (sparse sampling), from the problem's initial belief",
               "sextant plan"};
  SparseCliOptions o;
  std::string problem;
  ProblemInput input;
  app.add_option("--problem", problem,
                 "the problem to plan on (`sextant problems` lists them; default: beacon, "
                 "or tabular with --pomdp)")
      ->check(CLI::IsMember(problem_names()));
  auto* scen = app.add_option("--scenario", input.scenario, "beacon scenario file (JSON); default: the built-in one");
  auto* pomdp = app.add_option("--pomdp", input.pomdp, "plan on a discrete POMDP (Cassandra .POMDP file) instead");
  scen->excludes(pomdp);
  add_planner_options(app, o, true);
  if (auto code = parse_arguments(app, argc, argv)) return *code;
  return run_guarded("sextant plan", [&]() -> int {
    const Problem& chosen = chosen_problem(problem, input);
    check_fits(chosen.capacity, o.obs_samples, o.particles, chosen.name);
    return chosen.plan(input, o);
  });
}

}  // namespace sextant::cli
