// `sextant bench WHAT`: the benchmarks of docs/benchmarks.md.
// Each is defined in its own bench_*.cpp.
#include <cstdio>
#include <string_view>

#include "cli_common.hpp"

namespace sextant::cli {

int bench_exact(int argc, char** argv);
int bench_sparse(int argc, char** argv);
int bench_deploy(int argc, char** argv);
int bench_soak(int argc, char** argv);
int bench_suite(int argc, char** argv);
int bench_threads(int argc, char** argv);
int bench_merge(int argc, char** argv);
int bench_kernels(int argc, char** argv);

int cmd_bench(int argc, char** argv) {
  struct Bench {
    std::string_view name;
    std::string_view summary;
    CommandFn run;
  };
  static const Bench benches[] = {
      {"exact", "full vs adaptive exact planner on random POMDPs (the paper's Experiment 1, scaled)", bench_exact},
      {"sparse", "full vs adaptive sparse sampling (Experiments 2 and 3)", bench_sparse},
      {"deploy", "naive vs conservative vs exact sensor deployment (the supplement's example)", bench_deploy},
      {"soak", "many faulted missions in a row under a real deadline: does anything grow?", bench_soak},
      {"suite", "closed-loop episodes of every problem under every planner and baseline, paired seeds", bench_suite},
      {"threads", "worker threads on the sparse planners: speed-up, serial fraction, synchronisation", bench_threads},
      {"kernels", "the deepest level's batch kernels against this core's measured limits (a roofline)", bench_kernels},
      {"merge", "combine the --json outputs of the shards of one `bench sparse --shard i/n` run", bench_merge},
  };
  const std::string_view what = argc >= 2 ? argv[1] : "";
  for (const auto& b : benches) {
    if (b.name == what) return b.run(argc - 1, argv + 1);
  }
  std::FILE* out = (what == "--help" || what == "-h") ? stdout : stderr;
  std::fprintf(out, "Usage: sextant bench WHAT [options]   (sextant bench WHAT --help)\n\nBenchmarks:\n");
  for (const auto& b : benches) {
    std::fprintf(out, "  %-8.*s %.*s\n", static_cast<int>(b.name.size()), b.name.data(),
                 static_cast<int>(b.summary.size()), b.summary.data());
  }
  return out == stdout ? kExitOk : kExitUsage;
}

}  // namespace sextant::cli
