// `sextant exact`: the optimal root action of a discrete POMDP's depth-L
// belief tree, by the full planner or the adaptive topology planner with
// certified bounds (docs/cli.md).
#include <cstdio>
#include <iostream>
#include <map>
#include <string>

#include "cli_common.hpp"
#include "io/pomdp_file.hpp"
#include "planning/exact_session.hpp"
#include "planning/planner_threads.hpp"
#include "sparse_cli.hpp"

namespace sextant::cli {
namespace {

struct ExactArgs {
  std::string pomdp;
  int depth = 0;
  std::string planner = "adaptive";
  std::string strategy = "gap";
  double initial_original_fraction = -1.0;  // strategy's default
  int switch_per_iteration = 5;
  std::string lb_rule = "certified";
  int max_iterations = 1000000;
  int stored_depth = -1;
  double deadline_ms = 0.0;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: every core for the full planner, one for the adaptive one
  bool json = false;
};

std::string fixed(double x, int digits = 4) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

void print_full_text(const io::PomdpTables& tables, const ExactArgs& args, const planning::FullRun& run) {
  std::cout << "full exact planner, depth " << args.depth << " (" << args.depth + 1 << " decisions)\n\n";
  for (std::size_t a = 0; a < run.q.size(); ++a) {
    std::cout << "  Q*(b0, " << tables.action_label(static_cast<int>(a)) << ") = " << fixed(run.q[a], 6)
              << (static_cast<int>(a) == run.action ? "   <- optimal" : "") << "\n";
  }
  std::cout << "\noptimal action: " << tables.action_label(run.action) << " (index " << run.action << "), "
            << fixed(run.time_s * 1e3, 3) << " ms\n";
}

void print_adaptive_text(const io::PomdpTables& tables, const ExactArgs& args, const planning::AdaptiveRun& run) {
  const exact::AdaptiveResult& r = run.result;
  std::cout << "adaptive exact planner, depth " << args.depth << ", strategy " << args.strategy << ", " << args.lb_rule
            << " lower bound\n";
  if (args.lb_rule == "paper") {
    std::cout << "WARNING: the paper's lower-bound rule is not a guaranteed bound (docs/algorithm.md section 3);\n"
                 "         'certified' below means separated under that rule only.\n";
  }
  std::cout << "\n  iter  original nodes   time ms";
  for (int a = 0; a < tables.num_actions; ++a) std::cout << "   [lb, ub] " << tables.action_label(a);
  std::cout << "\n";
  // A long run prints its first and last iterations only.
  const std::size_t n = run.iterations.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (n > 24 && i == 10) std::cout << "  ... " << n - 20 << " iterations ...\n";
    if (n > 24 && i >= 10 && i + 10 < n) continue;
    const planning::IterationRecord& it = run.iterations[i];
    char head[64];
    std::snprintf(head, sizeof head, "  %4zu  %14zu  %8.3f", i, it.original_nodes, it.time_s * 1e3);
    std::cout << head;
    for (std::size_t a = 0; a < it.ub.size(); ++a)
      std::cout << "   [" << fixed(it.lb[a]) << ", " << fixed(it.ub[a]) << "]";
    std::cout << "\n";
  }
  std::cout << "\n";
  const std::string name = tables.action_label(r.action);
  if (r.certified) {
    std::cout << "certified: " << name << " (index " << r.action << ") is optimal: its lower bound exceeds the upper "
              << "bound of every other action by " << fixed(-r.regret_bound, 6) << "\n";
  } else {
    std::cout << "not certified (" << exact::to_string(r.outcome) << "): best so far " << name << " (index " << r.action
              << "), regret at most " << fixed(r.regret_bound, 6) << "\n";
  }
  std::cout << r.iterations << " iterations, " << r.original_nodes << " original nodes, " << r.stored_posterior_nodes
            << " stored posterior nodes, " << fixed(run.time_s * 1e3, 3) << " ms\n";
}

nlohmann::json adaptive_json(const io::PomdpTables& tables, const ExactArgs& args, const planning::AdaptiveRun& run,
                             std::size_t threads) {
  const exact::AdaptiveResult& r = run.result;
  nlohmann::json iterations = nlohmann::json::array();
  for (const planning::IterationRecord& it : run.iterations) {
    iterations.push_back({{"ub", it.ub},
                          {"lb", it.lb},
                          {"original_nodes", it.original_nodes},
                          {"switched", it.switched},
                          {"time_s", it.time_s}});
  }
  return {{"planner", "adaptive"},
          {"action", r.action},
          {"action_name", tables.action_label(r.action)},
          {"certified", r.certified},
          {"outcome", exact::to_string(r.outcome)},
          {"regret_bound", r.regret_bound},
          {"lb_rule", args.lb_rule},
          {"lb_is_guaranteed", args.lb_rule != "paper"},
          {"strategy", args.strategy},
          {"depth", args.depth},
          {"time_s", run.time_s},
          {"stored_posterior_nodes", r.stored_posterior_nodes},
          {"stored_propagated_nodes", r.stored_propagated_nodes},
          {"original_nodes", r.original_nodes},
          {"capacity_limited", r.capacity_limited},
          {"memory_bytes", sizeof(planning::HostExactPlanner)},
          {"threads", threads},
          {"iterations", iterations}};
}

}  // namespace

int cmd_exact(int argc, char** argv) {
  CLI::App app{
      "Finds the optimal root action of a discrete POMDP's depth-L belief tree (L observation levels\n"
      "below the root, L+1 decisions). 'full' solves the whole tree; 'adaptive' simplifies parts of it\n"
      "(the state becomes observable there), keeps upper and lower bounds on Q*(b0, a), and refines the\n"
      "topology until one action provably wins.",
      "exact"};
  ExactArgs args;
  app.add_option("--pomdp", args.pomdp, "Cassandra .POMDP file ('-' for standard input)")->required();
  app.add_option("--depth", args.depth, "L, observation levels below the root, in [0, 12]")
      ->required()
      ->check(CLI::Range(0, 12));
  app.add_option("--planner", args.planner, "full | adaptive")
      ->check(CLI::IsMember({"full", "adaptive"}))
      ->capture_default_str();
  app.add_option("--strategy", args.strategy, "topology refinement: gap (the bound overlap) | random (the paper's)")
      ->check(CLI::IsMember({"gap", "random"}))
      ->capture_default_str();
  app.add_option("--initial-original-fraction", args.initial_original_fraction,
                 "share of propagated nodes that start original, in [0, 1] (default: 0 for gap = start at\n"
                 "tau_O, the QMDP-like bound; 0.15 for random, as the paper); 1 starts at tau_Z")
      ->check(finite_range(0.0, 1.0));
  app.add_option("--switch-per-iteration", args.switch_per_iteration,
                 "simplified nodes switched back to original per iteration, in [1, 256]")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  app.add_option("--lb-rule", args.lb_rule,
                 "certified (a guaranteed lower bound: min below simplified nodes) | paper (Theorem 2's rule,\n"
                 "NOT a bound in general) | blind (guaranteed too, tighter: blind fixed-action policies below\n"
                 "simplified nodes; beyond the paper)")
      ->check(CLI::IsMember({"certified", "paper", "blind"}))
      ->capture_default_str();
  app.add_option("--max-iterations", args.max_iterations, "iteration budget, in [0, 100000000]")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  app.add_option("--stored-depth", args.stored_depth,
                 "store posterior nodes down to this depth, in [0, depth] (default depth - 1); deeper\n"
                 "subtrees are recomputed on demand")
      ->check(CLI::Range(0, 12));
  app.add_option("--deadline-ms", args.deadline_ms, "wall-clock budget of the adaptive planner, 0 = none")
      ->check(finite_range(0.0, 1e9))
      ->capture_default_str();
  app.add_option("--seed", args.seed, "seed of the random topology choices, an integer in [0, 2^64 - 1]")
      ->check(seed_value())
      ->capture_default_str();
  add_threads_option(app, args.threads);
  app.add_flag("--json", args.json, "print one JSON object on stdout");
  if (const auto code = parse_arguments(app, argc, argv)) return *code;

  return run_guarded("exact", [&]() -> int {
    const io::PomdpTables tables = io::read_cassandra_pomdp(args.pomdp);
    const TabularPomdp model = tables.view();
    // Unasked, the adaptive planner plans on one thread: its refinement's
    // tasks are too small to gain from more on the problems measured
    // (docs/benchmarks.md, the exact planners on worker threads).
    const std::size_t unasked = args.planner == "full" ? planning::default_threads() : 1;
    planning::PlannerThreads threads(args.threads > 0 ? static_cast<std::size_t>(args.threads) : unasked);
    if (args.planner == "full") {
      const planning::FullRun run = planning::run_full(model, args.depth, threads.executor());
      if (args.json) {
        print_json({{"planner", "full"},
                    {"q", run.q},
                    {"action", run.action},
                    {"action_name", tables.action_label(run.action)},
                    {"depth", args.depth},
                    {"time_s", run.time_s},
                    {"threads", threads.threads()}});
      } else {
        print_full_text(tables, args, run);
      }
      return kExitOk;
    }

    exact::AdaptiveOptions options;
    options.depth = args.depth;
    options.strategy = parse_strategy(args.strategy);
    options.initial_original_fraction = args.initial_original_fraction >= 0.0
                                            ? args.initial_original_fraction
                                            : default_initial_original_fraction(options.strategy);
    options.switch_per_iteration = args.switch_per_iteration;
    options.lb_rule = parse_lb_rule(args.lb_rule);
    options.max_iterations = args.max_iterations;
    options.seed = args.seed;
    if (args.stored_depth > args.depth) {
      std::cerr << "exact: --stored-depth: expected an integer in [0, " << args.depth << "] (the depth), got "
                << args.stored_depth << "\n";
      return kExitUsage;
    }
    options.stored_depth = args.stored_depth;
    if (const std::string why = planning::adaptive_planner_limits(model, options); !why.empty()) {
      throw InputError(args.pomdp + ": " + why);
    }
    const auto planner = planning::make_host_planner();
    planning::AdaptiveWorkers workers(threads.executor(),
                                      planning::HostExactPlanner::switch_values_doubles(model, options));
    const planning::AdaptiveRun run =
        planning::run_adaptive(*planner, model, options, true, args.deadline_ms / 1e3, workers.get());
    if (args.json) {
      print_json(adaptive_json(tables, args, run, threads.threads()));
    } else {
      print_adaptive_text(tables, args, run);
    }
    return kExitOk;
  });
}

}  // namespace sextant::cli
