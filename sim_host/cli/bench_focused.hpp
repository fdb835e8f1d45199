#pragma once
// The focused planner's rows of `sextant bench sparse` (bench_focused.cpp for
// Experiment 3; bench_sparse.cpp builds Experiment 2's with the same series).
#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_stats.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sparse_cli.hpp"

namespace sextant::cli {

struct FocusedBenchOptions {
  int seeds = 50;              // first planning sessions
  int full_seeds = 5;          // of those, how many the plain full planner checks (6-9 s each)
  int mission_seeds = 20;      // 10-step missions
  int full_mission_seeds = 2;  // of those, how many the plain full planner replans step by step
  int threads = 1;             // > 1: each first session also planned on this many worker threads
};

// One row per series, printed to stderr as it completes.
nlohmann::json bench_focused(const FocusedBenchOptions& options);

// The focused sessions of one row, and those the full planner checked.
struct FocusedSeries {
  std::vector<double> focused, full, expanded, opened, regret;
  int sessions = 0, certified = 0, checked = 0, certified_checked = 0, agree = 0, certified_agree = 0;
  std::map<std::string, int> outcomes;

  void add(const SparseResult& r, const sparse::FocusedStats& st, double seconds) {
    focused.push_back(seconds);
    expanded.push_back(static_cast<double>(st.expanded_nodes));
    opened.push_back(static_cast<double>(st.opened_posteriors));
    regret.push_back(r.regret_bound);
    ++sessions;
    certified += r.certified ? 1 : 0;
    ++outcomes[sparse::to_string(r.outcome)];
  }
  // The full planner's session f on the same belief and seed as the focused
  // session r; seed and step (0 for a first session) name it in the warning.
  void check(const SparseResult& r, const SparseResult& f, double full_seconds, int seed, int step) {
    full.push_back(full_seconds);
    ++checked;
    agree += r.action == f.action ? 1 : 0;
    if (r.certified) {
      ++certified_checked;
      certified_agree += r.action == f.action ? 1 : 0;
      // The bounds are on the full planner's own Q, so this is a bug, not noise.
      if (r.action != f.action) {
        std::fprintf(stderr,
                     "\n*** WARNING: the focused planner CERTIFIED action %d, but the full planner chose %d "
                     "(seed %d, step %d): its certificate is broken ***\n\n",
                     r.action, f.action, seed, step);
      }
    }
  }
  nlohmann::json json(const std::string& name) const {
    std::vector<double> sorted = focused;
    std::sort(sorted.begin(), sorted.end());
    const double mf = median(full), mo = median(focused);
    return {{"name", name},
            {"sessions", sessions},
            {"median_focused_s", mo},
            {"p90_focused_s", sorted.empty() ? 0.0 : sorted[std::min(sorted.size() - 1, sorted.size() * 9 / 10)]},
            {"median_full_s", mf},
            {"ratio_full_over_focused", mo > 0 && !full.empty() ? mf / mo : 0.0},
            {"certified", certified},
            {"certified_fraction", sessions > 0 ? static_cast<double>(certified) / sessions : 0.0},
            {"checked_against_full", checked},
            {"same_action", agree},
            {"certified_checked", certified_checked},
            {"certified_same_action", certified_agree},
            {"certified_broken", certified_checked - certified_agree},
            {"median_nodes_expanded", median(expanded)},
            {"median_opened_posteriors", median(opened)},
            {"median_regret_bound", median(regret)},
            {"outcomes", outcomes}};
  }
};

// A focused row on stderr (a loud line when a certificate was broken).
void print_focused_row(const nlohmann::json& r);

}  // namespace sextant::cli
