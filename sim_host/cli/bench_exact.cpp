// `sextant bench exact`: the paper's Experiment 1 (random POMDPs with
// |Z| = 20, |A| = 2, |X| = 3 at L = 2) scaled to L = 3 and 4: the full and the
// adaptive planners on the same problems in the same process.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench_exact_threads.hpp"
#include "bench_stats.hpp"
#include "cli_common.hpp"
#include "io/cpu_clock.hpp"
#include "io/random_pomdp.hpp"
#include "planning/exact_session.hpp"
#include "planning/planner_threads.hpp"

namespace sextant::cli {
namespace {

struct BenchArgs {
  int seeds = 30;
  std::vector<int> depths{2, 3, 4};
  int states = 3;
  int actions = 2;
  int observations = 20;
  double min_time_ms = 20.0;
  std::vector<int> threads{1};
  bool json = false;
};

using io::thread_cpu_seconds;

struct Timing {
  double wall_s = 0.0;
  double cpu_s = 0.0;  // of this thread: not inflated when the machine is shared
};

// Repeats `run` until at least `min_s` has passed (at least once) and returns
// the mean time of one run: the full planner at L = 2 takes microseconds.
template <class F>
Timing time_per_run(F&& run, double min_s) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const double cpu_start = thread_cpu_seconds();
  int reps = 0;
  double elapsed = 0.0;
  do {
    run();
    ++reps;
    elapsed = seconds_since(start);
  } while (elapsed < min_s && reps < 100000);
  return {elapsed / reps, (thread_cpu_seconds() - cpu_start) / reps};
}

// The parallel code path on the calling thread alone, its batches timed:
// the share of a session spent outside them is the serial fraction (Amdahl's
// s), which no thread count shortens.
class TimedSerialExecutor final : public Executor {
 public:
  [[nodiscard]] std::size_t workers() const override { return 1; }
  void run(TaskBatch& batch, std::size_t count) override {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t t = 0; t < count; ++t) batch.run(t, 0);
    batch_s += seconds_since(start);
  }
  double batch_s = 0.0;
};

struct Config {
  const char* name;
  exact::Strategy strategy;
  exact::LbRule lb_rule;
  double fraction;
  int switches;
};

}  // namespace

int bench_exact(int argc, char** argv) {
  CLI::App app{
      "Benchmarks the exact planners on seeded random POMDPs (the paper's Experiment 1: |X| = 3, |A| = 2,\n"
      "|Z| = 20, L = 2; here also L = 3 and 4). Per seed, each planner is timed in this process, repeated\n"
      "until --min-time-ms has passed; the table gives medians over the seeds and checks that a certified\n"
      "action equals argmax Q*. Build in Release (the README's main job does) for meaningful times.",
      "bench exact"};
  BenchArgs args;
  app.add_option("--seeds", args.seeds, "number of random problems per depth, in [1, 10000]")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--depths", args.depths, "depths L to run, each in [1, 6]")->check(CLI::Range(1, 6))->delimiter(',');
  app.add_option("--states", args.states, "|X|, in [1, 64]")->check(CLI::Range(1, 64))->capture_default_str();
  app.add_option("--actions", args.actions, "|A|, in [1, 16]")->check(CLI::Range(1, 16))->capture_default_str();
  app.add_option("--observations", args.observations, "|Z|, in [1, 256]")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  app.add_option("--min-time-ms", args.min_time_ms, "repeat each timed run for at least this long, in [0, 10000]")
      ->check(finite_range(0.0, 10000.0))
      ->capture_default_str();
  app.add_option("--threads", args.threads,
                 "worker threads of both planners, each in [1, 64] (default 1: the tables of docs/benchmarks.md); a\n"
                 "list such as 1,2 times every count on the same seeds, adds the speed-up table, and checks that\n"
                 "every count gives the first count's results")
      ->check(CLI::Range(1, static_cast<int>(kMaxExecutorWorkers)))
      ->delimiter(',');
  app.add_flag("--json", args.json, "print one JSON object on stdout");
  if (const auto code = parse_arguments(app, argc, argv)) return *code;

  return run_guarded("bench exact", [&]() -> int {
    const Config configs[] = {
        {"gap, certified lb", exact::Strategy::gap, exact::LbRule::certified, 0.0, 5},
        {"random (the paper's), certified lb", exact::Strategy::random, exact::LbRule::certified,
         kPaperInitialOriginalFraction, 5},
        {"gap, blind lb", exact::Strategy::gap, exact::LbRule::blind, 0.0, 5},
    };
    const auto planner = planning::make_host_planner();
    const double min_s = args.min_time_ms / 1e3;
    // One pool per thread count, each with the adaptive planner's workspace,
    // made before any planning.
    const std::size_t n_counts = args.threads.size();
    std::vector<std::unique_ptr<planning::PlannerThreads>> pools;
    std::vector<std::unique_ptr<planning::AdaptiveWorkers>> adaptive_workers;
    exact::AdaptiveOptions widest;
    widest.switch_per_iteration = 5;  // every configuration's
    const std::size_t values = planning::HostExactPlanner::switch_values_doubles(
        io::make_random_pomdp(args.states, args.actions, args.observations, 1).view(), widest);
    for (const int n : args.threads) {
      pools.push_back(std::make_unique<planning::PlannerThreads>(static_cast<std::size_t>(n)));
      adaptive_workers.push_back(std::make_unique<planning::AdaptiveWorkers>(pools.back()->executor(), values));
    }
    ExactThreadsTable threads_table(args.threads);
    TimedSerialExecutor timed;
    std::unique_ptr<planning::HostExactPlanner::WorkerScratch> one_scratch(
        new planning::HostExactPlanner::WorkerScratch);
    std::vector<double> one_values(values);
    planning::HostExactPlanner::Workers one_worker{&timed, {one_scratch.get(), 1}, one_values};
    nlohmann::json rows = nlohmann::json::array();
    std::ostringstream table;
    table << "| L | configuration | full median CPU ms | adaptive median CPU ms | speed-up (ratio of medians) "
             "| median per-seed speed-up | full median wall ms | adaptive median wall ms | median iterations | "
             "certified "
             "| certified = argmax Q* |\n"
             "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const int depth : args.depths) {
      std::vector<double> full_wall, full_cpu;
      const std::size_t n_configs = std::size(configs);
      std::vector<std::vector<double>> wall(n_configs), cpu(n_configs), ratios(n_configs), iterations(n_configs);
      std::vector<int> certified(n_configs, 0), agree(n_configs, 0);
      threads_table.start_depth(depth, n_configs + 1);
      for (int seed = 1; seed <= args.seeds; ++seed) {
        const io::PomdpTables tables =
            io::make_random_pomdp(args.states, args.actions, args.observations, static_cast<std::uint64_t>(seed));
        const TabularPomdp model = tables.view();
        planning::FullRun full;
        const Timing full_t =
            time_per_run([&] { full = planning::run_full(model, depth, pools[0]->executor()); }, min_s);
        full_wall.push_back(full_t.wall_s);
        full_cpu.push_back(full_t.cpu_s);
        threads_table.add(0, 0, full_t.wall_s, true);
        for (std::size_t k = 1; k < n_counts; ++k) {
          planning::FullRun other;
          const Timing t = time_per_run([&] { other = planning::run_full(model, depth, pools[k]->executor()); }, min_s);
          threads_table.add(0, k, t.wall_s, other.q == full.q);
        }
        for (std::size_t c = 0; c < n_configs; ++c) {
          exact::AdaptiveOptions options;
          options.depth = depth;
          options.strategy = configs[c].strategy;
          options.initial_original_fraction = configs[c].fraction;
          options.lb_rule = configs[c].lb_rule;
          options.switch_per_iteration = configs[c].switches;
          options.seed = static_cast<std::uint64_t>(seed);
          planning::AdaptiveRun run;
          const Timing t = time_per_run(
              [&] { run = planning::run_adaptive(*planner, model, options, false, 0.0, adaptive_workers[0]->get()); },
              min_s);
          const std::vector<double> ub(planner->root_ub().begin(), planner->root_ub().end());
          const std::vector<double> lb(planner->root_lb().begin(), planner->root_lb().end());
          threads_table.add(c + 1, 0, t.wall_s, true);
          for (std::size_t k = 1; k < n_counts; ++k) {
            planning::AdaptiveRun other;
            const Timing tk = time_per_run(
                [&] {
                  other = planning::run_adaptive(*planner, model, options, false, 0.0, adaptive_workers[k]->get());
                },
                min_s);
            const bool same = other.result.action == run.result.action &&
                              other.result.iterations == run.result.iterations &&
                              other.result.original_nodes == run.result.original_nodes &&
                              other.result.stored_posterior_nodes == run.result.stored_posterior_nodes &&
                              std::equal(ub.begin(), ub.end(), planner->root_ub().begin()) &&
                              std::equal(lb.begin(), lb.end(), planner->root_lb().begin());
            threads_table.add(c + 1, k, tk.wall_s, same);
          }
          if (n_counts > 1) {
            timed.batch_s = 0.0;
            const planning::AdaptiveRun one = planning::run_adaptive(*planner, model, options, false, 0.0, &one_worker);
            threads_table.add_serial_fraction(c + 1, 1.0 - timed.batch_s / one.time_s);
          }
          wall[c].push_back(t.wall_s);
          cpu[c].push_back(t.cpu_s);
          ratios[c].push_back(full_t.cpu_s / t.cpu_s);
          iterations[c].push_back(run.result.iterations);
          if (run.result.certified) {
            ++certified[c];
            if (run.result.action == full.action) ++agree[c];
          }
        }
        std::cerr << "\rbench exact: L=" << depth << " seed " << seed << "/" << args.seeds << "   " << std::flush;
      }
      std::cerr << "\n";
      for (std::size_t c = 0; c < n_configs; ++c) {
        const double full_ms = median(full_cpu) * 1e3, adaptive_ms = median(cpu[c]) * 1e3;
        char line[512];
        std::snprintf(line, sizeof line,
                      "| %d | %s | %.3f | %.3f | %.1fx | %.1fx | %.3f | %.3f | %.0f | %d/%d | %d/%d |\n", depth,
                      configs[c].name, full_ms, adaptive_ms, full_ms / adaptive_ms, median(ratios[c]),
                      median(full_wall) * 1e3, median(wall[c]) * 1e3, median(iterations[c]), certified[c], args.seeds,
                      agree[c], certified[c]);
        table << line;
        rows.push_back({{"depth", depth},
                        {"strategy", configs[c].name},
                        {"full_median_cpu_s", median(full_cpu)},
                        {"adaptive_median_cpu_s", median(cpu[c])},
                        {"full_median_s", median(full_wall)},
                        {"adaptive_median_s", median(wall[c])},
                        {"speedup_of_medians", full_ms / adaptive_ms},
                        {"median_per_seed_speedup", median(ratios[c])},
                        {"median_iterations", median(iterations[c])},
                        {"certified", certified[c]},
                        {"certified_equal_argmax", agree[c]},
                        {"seeds", args.seeds}});
      }
      threads_table.finish_depth([&](std::size_t p) { return p == 0 ? std::string("full") : configs[p - 1].name; });
    }
    if (args.json) {
      print_json({{"benchmark", "exact"},
                  {"machine", cpu_model()},
                  {"states", args.states},
                  {"actions", args.actions},
                  {"observations", args.observations},
                  {"threads", args.threads},
                  {"rows", rows},
                  {"thread_rows", threads_table.json()}});
    } else {
      const std::string threads_note =
          args.threads[0] == 1 ? "one thread" : std::to_string(args.threads[0]) + " threads";
      std::cout << "machine: " << cpu_model() << " (" << threads_note
                << "; CPU = this thread's CPU time, wall = elapsed)\n"
                << "problems: |X| = " << args.states << ", |A| = " << args.actions << ", |Z| = " << args.observations
                << ", seeds 1.." << args.seeds << ", rewards uniform in [0, 1], discount 0.95\n\n"
                << table.str();
      if (n_counts > 1)
        std::cout << "\nwall-clock time per thread count, on the same seeds:\n\n" << threads_table.text();
    }
    return kExitOk;
  });
}

}  // namespace sextant::cli
