#pragma once
// The focused planner's rows of `sextant bench sparse` (bench_focused.cpp for
// Experiment 3; bench_sparse.cpp builds Experiment 2's with the same series).
#include <nlohmann/json.hpp>

#include "bench_focused_series.hpp"
#include "bench_shard.hpp"

namespace sextant::cli {

struct FocusedBenchOptions {
  int seeds = 50;              // first planning sessions
  int full_seeds = 5;          // of those, how many the plain full planner checks (6-9 s each)
  int mission_seeds = 20;      // 10-step missions
  int full_mission_seeds = 2;  // of those, how many the plain full planner replans step by step
  int threads = 1;             // > 1: each first session also planned on this many worker threads
  Shard shard;                 // the seeds this process runs (--shard i/n)
};

// One row per series, printed to stderr as it completes.
nlohmann::json bench_focused(const FocusedBenchOptions& options);

}  // namespace sextant::cli
