// `sextant bench deploy`: the supplement's sensor-deployment example. For each
// grid (10 x 10 and 40 x 40 by default) one random SPD prior, its set-up timed
// step by step, then k greedy decisions by naive, conservative and exact from
// the same prior in this one process: times, ratios, and whether the decisions
// are identical.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "bench_stats.hpp"
#include "cli_common.hpp"
#include "io/cpu_clock.hpp"
#include "io/deploy_prior.hpp"
#include "io/deploy_session.hpp"

namespace sextant::cli {
namespace {

struct BenchRow {
  int grid = 0;
  infospace::Index n = 0;
  double prior_s = 0.0, factorise_s = 0.0, marginals_s = 0.0;
  double prior_cpu_s = 0.0, factorise_cpu_s = 0.0, marginals_cpu_s = 0.0;
  double time_s[3] = {0.0, 0.0, 0.0};  // naive, conservative, exact; wall clock
  double cpu_s[3] = {0.0, 0.0, 0.0};   // the same in CPU time of the thread
  std::vector<infospace::Index> chosen[3];
  bool identical = false;
};

std::vector<int> parse_grids(const std::string& text) {
  std::vector<int> grids;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const long value = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || value < 1 || value > 50) return {};
    grids.push_back(static_cast<int>(value));
  }
  return grids;
}

}  // namespace

int bench_deploy(int argc, char** argv) {
  CLI::App app{
      "Naive vs conservative vs exact greedy sensor deployment (the supplement's example and its\n"
      "Appendix D): random SPD prior on each N x N grid, k decisions by each method from the same\n"
      "prior, measured in one run. Set-up (prior generation, factorisation into R, diag(Sigma) by\n"
      "the recursions) is timed separately. Build in Release for meaningful times.",
      "bench deploy"};
  std::string grids_text = "10,40";
  int sensors = 10;
  double noise_var = 0.1;
  std::uint64_t seed = 1;
  bool json = false;
  app.add_option("--grids", grids_text, "comma-separated grid sides N, each in [1, 50] (default 10,40)");
  app.add_option("--sensors", sensors, "decisions per method, in [1, n] (default 10)")->check(CLI::PositiveNumber);
  app.add_option("--noise-var", noise_var, "measurement noise variance, > 0 (default 0.1)");
  app.add_option("--seed", seed, "seed of the random priors, in [0, 2^64 - 1] (default 1)")->check(seed_value());
  app.add_flag("--json", json, "print one JSON object");
  if (const auto code = parse_arguments(app, argc, argv)) return *code;
  const std::vector<int> grids = parse_grids(grids_text);
  if (grids.empty()) {
    std::cerr << "bench deploy: --grids: expected comma-separated integers in [1, 50], got '" << grids_text << "'\n";
    return kExitUsage;
  }
  if (!(noise_var > 0.0) || !std::isfinite(noise_var)) {
    std::cerr << "bench deploy: --noise-var: expected a finite number > 0\n";
    return kExitUsage;
  }
  for (const int g : grids) {
    if (sensors > g * g) {
      std::cerr << "bench deploy: --sensors: expected at most n = " << g * g << " for grid " << g << ", got " << sensors
                << "\n";
      return kExitUsage;
    }
  }

  return run_guarded("bench deploy", [&]() -> int {
    std::vector<BenchRow> rows;
    const infospace::Method methods[3] = {infospace::Method::naive, infospace::Method::conservative,
                                          infospace::Method::exact};
    for (const int grid : grids) {
      BenchRow row;
      row.grid = grid;
      row.n = static_cast<infospace::Index>(grid) * grid;
      const double cpu_start = io::thread_cpu_seconds();
      const auto start = std::chrono::steady_clock::now();
      const io::DeployPrior prior = io::make_random_prior(grid, seed);
      row.prior_s = seconds_since(start);
      row.prior_cpu_s = io::thread_cpu_seconds() - cpu_start;
      io::DeploySession session(row.n);
      row.factorise_s = session.factorise(prior);
      row.marginals_s = session.recover_marginals();
      row.factorise_cpu_s = session.factorise_cpu_s();
      row.marginals_cpu_s = session.marginals_cpu_s();
      for (int m = 0; m < 3; ++m) {
        if (!json) std::cerr << "grid " << grid << ": " << infospace::to_string(methods[m]) << "...\n";
        const io::DeployRun run = session.run(methods[m], noise_var, sensors, false);
        row.time_s[m] = run.time_s;
        row.cpu_s[m] = run.cpu_s;
        for (const infospace::Decision& d : run.decisions) row.chosen[m].push_back(d.cell);
      }
      row.identical = row.chosen[0] == row.chosen[2] && row.chosen[1] == row.chosen[2];
      rows.push_back(std::move(row));
    }

    if (json) {
      nlohmann::json out;
      out["benchmark"] = "deploy";
      out["sensors"] = sensors;
      out["noise_var"] = noise_var;
      out["seed"] = seed;
      out["rows"] = nlohmann::json::array();
      for (const BenchRow& r : rows) {
        out["rows"].push_back({{"grid", r.grid},
                               {"n", r.n},
                               {"prior_s", r.prior_s},
                               {"factorise_s", r.factorise_s},
                               {"marginals_s", r.marginals_s},
                               {"naive_s", r.time_s[0]},
                               {"conservative_s", r.time_s[1]},
                               {"exact_s", r.time_s[2]},
                               {"ratio_naive_conservative", r.time_s[0] / r.time_s[1]},
                               {"ratio_naive_exact", r.time_s[0] / r.time_s[2]},
                               {"cpu_ratio_naive_conservative", r.cpu_s[0] / r.cpu_s[1]},
                               {"cpu_ratio_naive_exact", r.cpu_s[0] / r.cpu_s[2]},
                               {"prior_cpu_s", r.prior_cpu_s},
                               {"factorise_cpu_s", r.factorise_cpu_s},
                               {"marginals_cpu_s", r.marginals_cpu_s},
                               {"naive_cpu_s", r.cpu_s[0]},
                               {"conservative_cpu_s", r.cpu_s[1]},
                               {"exact_cpu_s", r.cpu_s[2]},
                               {"identical", r.identical},
                               {"chosen", r.chosen[2]}});
      }
      print_json(out);
      return kExitOk;
    }
    std::printf("deploy benchmark: %d greedy decisions per method, noise variance %g, random SPD prior (seed %llu)\n\n",
                sensors, noise_var, static_cast<unsigned long long>(seed));
    const auto table = [&](const char* clock, bool cpu) {
      std::printf("%s\n\n", clock);
      std::printf(
          "| grid | n | prior (s) | factorise (s) | diag(Sigma) (s) | naive (s) | conservative (s) | exact (s) "
          "| naive / conservative | naive / exact | identical decisions |\n");
      std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
      for (const BenchRow& r : rows) {
        const double* t = cpu ? r.cpu_s : r.time_s;
        std::printf("| %d x %d | %lld | %.3f | %.3f | %.3f | %.4g | %.4g | %.4g | %.0f | %.0f | %s |\n", r.grid, r.grid,
                    static_cast<long long>(r.n), cpu ? r.prior_cpu_s : r.prior_s,
                    cpu ? r.factorise_cpu_s : r.factorise_s, cpu ? r.marginals_cpu_s : r.marginals_s, t[0], t[1], t[2],
                    t[0] / t[1], t[0] / t[2], r.identical ? "yes" : "NO");
      }
      std::printf("\n");
    };
    table("wall-clock time:", false);
    table("CPU time of the benchmark thread (what the machine's other load does not inflate):", true);
    std::printf("\nchosen cells (exact):\n");
    for (const BenchRow& r : rows) {
      std::printf("  %d x %d:", r.grid, r.grid);
      for (const infospace::Index c : r.chosen[2]) std::printf(" %lld", static_cast<long long>(c));
      std::printf("\n");
    }
    return kExitOk;
  });
}

}  // namespace sextant::cli
