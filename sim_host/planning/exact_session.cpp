#include "planning/exact_session.hpp"

#include <chrono>
#include <span>

#include "io/cpu_clock.hpp"
#include "sextant/pomdp/exact_full.hpp"

namespace sextant::planning {
namespace {

using Clock = std::chrono::steady_clock;
using io::seconds_since;

class Recorder final : public exact::IterationObserver {
 public:
  Recorder(std::vector<IterationRecord>& out, Clock::time_point start) : out_(out), start_(start) {}
  void on_iteration(const exact::IterationReport& r) override {
    out_.push_back(
        {{r.ub.begin(), r.ub.end()}, {r.lb.begin(), r.lb.end()}, r.original_nodes, r.switched, seconds_since(start_)});
  }

 private:
  std::vector<IterationRecord>& out_;
  Clock::time_point start_;
};

class WallDeadline final : public Deadline {
 public:
  WallDeadline(Clock::time_point start, double seconds) : start_(start), seconds_(seconds) {}
  bool expired() const override { return seconds_ > 0.0 && seconds_since(start_) >= seconds_; }

 private:
  Clock::time_point start_;
  double seconds_;
};

}  // namespace

std::string full_planner_limits(const TabularPomdp& model, int depth) {
  if (depth < 0 || depth > 64) return "depth: expected an integer in [0, 64], got " + std::to_string(depth);
  (void)model;
  return {};
}

std::string adaptive_planner_limits(const TabularPomdp& model, const exact::AdaptiveOptions& options) {
  using P = exact::HostProfile;
  if (model.num_states > P::kMaxStates) {
    return "states: the adaptive exact planner is compiled for at most " + std::to_string(P::kMaxStates) +
           " states, the file has " + std::to_string(model.num_states);
  }
  if (model.num_actions > P::kMaxActions) {
    return "actions: the adaptive exact planner is compiled for at most " + std::to_string(P::kMaxActions) +
           " actions, the file has " + std::to_string(model.num_actions);
  }
  if (options.depth < 0 || options.depth > P::kMaxDepth) {
    return "depth: expected an integer in [0, " + std::to_string(P::kMaxDepth) + "], got " +
           std::to_string(options.depth);
  }
  if (options.switch_per_iteration < 1 || options.switch_per_iteration > P::kMaxSwitchPerIteration) {
    return "switch-per-iteration: expected an integer in [1, " + std::to_string(P::kMaxSwitchPerIteration) + "], got " +
           std::to_string(options.switch_per_iteration);
  }
  return {};
}

FullRun run_full(const TabularPomdp& model, int depth, Executor* executor) {
  FullRun run;
  run.q.assign(static_cast<std::size_t>(model.num_actions), 0.0);
  const std::size_t workers = executor != nullptr ? executor->workers() : 1;
  const std::size_t doubles = exact::full_workspace_doubles(model.num_states, depth);
  std::vector<double> storage(workers * doubles);
  std::vector<std::span<double>> workspaces;
  for (std::size_t w = 0; w < workers; ++w) workspaces.emplace_back(storage.data() + w * doubles, doubles);
  std::vector<double> slots(static_cast<std::size_t>(model.num_actions) *
                            static_cast<std::size_t>(model.num_observations));
  const auto start = Clock::now();
  const Status status = workers > 1 ? exact::solve_full(model, depth, run.q, *executor, workspaces, slots)
                                    : exact::solve_full(model, depth, run.q, workspaces[0]);
  run.time_s = seconds_since(start);
  SEXTANT_CHECK(status == Status::ok);
  run.action = argmax(run.q);
  return run;
}

AdaptiveWorkers::AdaptiveWorkers(Executor* executor, std::size_t values) {
  if (executor == nullptr || executor->workers() <= 1) return;
  // Written before read: `new T[n]` leaves the pages untouched until then.
  scratch_.reset(new HostExactPlanner::WorkerScratch[executor->workers()]);
  values_.assign(values, 0.0);
  workers_ = {executor, {scratch_.get(), executor->workers()}, values_};
}

AdaptiveRun run_adaptive(HostExactPlanner& planner, const TabularPomdp& model, const exact::AdaptiveOptions& options,
                         bool record_iterations, double deadline_s, HostExactPlanner::Workers* workers) {
  AdaptiveRun run;
  const auto start = Clock::now();
  Recorder recorder(run.iterations, start);
  const WallDeadline deadline(start, deadline_s);
  run.result = planner.plan(model, options, deadline, record_iterations ? &recorder : nullptr, workers);
  run.time_s = seconds_since(start);
  return run;
}

// `new T` rather than make_unique: default-initialisation leaves the node
// pools' raw storage untouched, so unused capacity costs no page faults.
std::unique_ptr<HostExactPlanner> make_host_planner() {
  return std::unique_ptr<HostExactPlanner>(new HostExactPlanner);
}

int argmax(const std::vector<double>& values) {
  int best = 0;
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (values[i] > values[static_cast<std::size_t>(best)]) best = static_cast<int>(i);
  }
  return best;
}

}  // namespace sextant::planning
