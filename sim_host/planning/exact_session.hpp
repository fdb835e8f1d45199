#pragma once
// Runs the exact planners on a host-loaded POMDP and records what the command
// line and the benchmark report: Q*, bounds per iteration, wall-clock times.
// Shared by `sextant exact` and `sextant bench exact`.
#include <memory>
#include <string>
#include <vector>

#include "sextant/base/executor.hpp"
#include "sextant/pomdp/exact_adaptive.hpp"
#include "sextant/pomdp/exact_profiles.hpp"
#include "sextant/pomdp/tabular_pomdp.hpp"

namespace sextant::planning {

using HostExactPlanner = exact::AdaptiveExactPlanner<exact::HostProfile>;

struct FullRun {
  std::vector<double> q;
  int action = 0;
  double time_s = 0.0;
};

struct IterationRecord {
  std::vector<double> ub;
  std::vector<double> lb;
  std::size_t original_nodes = 0;
  std::size_t switched = 0;
  double time_s = 0.0;  // since the planner started
};

struct AdaptiveRun {
  exact::AdaptiveResult result;
  std::vector<IterationRecord> iterations;  // iteration 0 is the initial topology
  double time_s = 0.0;
};

// Checks that the model fits the full planner's limits (none beyond memory)
// and returns an empty string, or the reason it does not.
std::string full_planner_limits(const TabularPomdp& model, int depth);
// The same for the compiled capacities of the adaptive planner.
std::string adaptive_planner_limits(const TabularPomdp& model, const exact::AdaptiveOptions& options);

// On `executor`'s workers when one is given (the root's children as tasks,
// exact::solve_full): the same q for every worker count.
FullRun run_full(const TabularPomdp& model, int depth, Executor* executor = nullptr);

// The adaptive planner's parallel workspace on `executor` (its workers'
// scratch and the switch slots), allocated here, before planning. get() is
// what run_adaptive takes: null without an executor or with one worker (the
// serial planner). `values` doubles: HostExactPlanner::switch_values_doubles
// of the largest plan it serves.
class AdaptiveWorkers {
 public:
  AdaptiveWorkers(Executor* executor, std::size_t values);
  HostExactPlanner::Workers* get() { return scratch_ ? &workers_ : nullptr; }

 private:
  std::unique_ptr<HostExactPlanner::WorkerScratch[]> scratch_;
  std::vector<double> values_;
  HostExactPlanner::Workers workers_;
};

// `record_iterations` false skips the per-iteration log (benchmarks: it
// would be measured too). With `workers`, each iteration's switches are
// tasks on its executor: the same result.
AdaptiveRun run_adaptive(HostExactPlanner& planner, const TabularPomdp& model, const exact::AdaptiveOptions& options,
                         bool record_iterations = true, double deadline_s = 0.0,
                         HostExactPlanner::Workers* workers = nullptr);

// The planner workspace lives on the heap of the host tool, allocated once.
std::unique_ptr<HostExactPlanner> make_host_planner();

// argmax with the lowest index winning ties.
int argmax(const std::vector<double>& values);

}  // namespace sextant::planning
