#pragma once
// What `sextant bench suite` asks of a problem and gets back from it. A
// problem joins the suite by giving its entry of the problem table
// (problems.hpp) a `suite` function, which runs the episodes of every planner
// on its own model (suite_runner.hpp does the work) and returns one row per
// planner.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sextant::cli {

struct SuiteOptions {
  int episodes = 200;
  double budget_ms = 0.0;  // per planning step, CPU-independent wall clock; 0: none
  std::uint64_t seed = 1;
  std::vector<std::string> planners;  // which planners; empty: all
  // Planner settings; < 0 keeps the problem's own choice.
  int depth = -1;
  int obs_samples = -1;
  int particles = -1;
  int max_iterations = -1;
  int max_steps = -1;    // the episode's cap
  bool progress = true;  // a line per planner on stderr as episodes finish
};

struct SuiteRow {
  std::string problem;
  std::string planner;
  int episodes = 0;
  std::vector<double> returns;  // discounted return of each episode
  double mean_return = 0.0;
  double ci95 = 0.0;                       // half-width of the normal 95% interval of the mean
  std::optional<double> success_rate;      // where the problem defines success
  std::optional<double> success_ci95;      // half-width of its normal 95% interval, 1.96 sqrt(p (1 - p) / n)
  std::optional<std::int64_t> collisions;  // where the problem has obstacles
  double mean_steps = 0.0;
  double median_step_s = 0.0;  // planning time per step, CPU time of the thread
  double p99_step_s = 0.0;
  std::size_t memory_bytes = 0;  // the planner's workspace (its pools and buffers)
  // The settings the row ran with.
  int depth = 0, obs_samples = 0, particles = 0, max_iterations = 0, max_steps = 0;
};

}  // namespace sextant::cli
