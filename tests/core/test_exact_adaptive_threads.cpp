// The adaptive exact planner on worker threads gives the serial planner's
// result bit for bit (pomdp/exact_adaptive_switch.hpp): for 1, 2, 3 and 8
// threads, on Tiger and seeded random POMDPs, at several depths, strategies,
// lower-bound rules, stored depths and switch counts, down to a node pool
// that runs out: the action, certification, outcome, regret bound,
// iterations, node counts, root bounds, and every iteration's bounds and
// counts. Planning with the threads on allocates nothing.
//
// SEXTANT_TEST_THREADS (the environment variable) adds one more thread count,
// as in test_thread_count_equality.cpp.
#include <doctest/doctest.h>

#include <cstdlib>
#include <memory>
#include <vector>

#include "alloc_guard.hpp"
#include "same_value.hpp"
#include "sextant/pomdp/exact_adaptive.hpp"
#include "sextant/pomdp/exact_profiles.hpp"
#include "sextant/threads/thread_pool.hpp"
#include "test_models.hpp"
#include "thread_counts.hpp"

using namespace sextant;
using exact::AdaptiveOptions;
using exact::LbRule;
using exact::Strategy;

namespace {

using Planner = exact::AdaptiveExactPlanner<exact::TestProfile>;
constexpr int kS = 8, kA = 4, kZ = 6;

using test::same;

using test::thread_counts;

// Every iteration's report, in storage allocated before planning.
class Recorder final : public exact::IterationObserver {
 public:
  static constexpr std::size_t kCapacity = 20000;
  struct Record {
    int iteration = 0;
    double ub[kA] = {};
    double lb[kA] = {};
    std::size_t original_nodes = 0;
    std::size_t switched = 0;
  };
  Recorder() : records_(kCapacity) {}
  void on_iteration(const exact::IterationReport& r) override {
    if (count_ < kCapacity) {
      Record& out = records_[count_];
      out.iteration = r.iteration;
      for (std::size_t a = 0; a < r.ub.size() && a < kA; ++a) {
        out.ub[a] = r.ub[a];
        out.lb[a] = r.lb[a];
      }
      out.original_nodes = r.original_nodes;
      out.switched = r.switched;
    }
    ++count_;
  }
  void clear() { count_ = 0; }
  [[nodiscard]] std::size_t count() const { return count_; }
  [[nodiscard]] const Record& operator[](std::size_t i) const { return records_[i]; }

 private:
  std::vector<Record> records_;
  std::size_t count_ = 0;
};

struct Setting {
  int depth;
  Strategy strategy;
  LbRule lb_rule;
  int stored_depth;  // -1: the default
  int switches;
  bool stop_when_certified;
};

constexpr Setting kSettings[] = {
    {1, Strategy::gap, LbRule::certified, -1, 5, true},
    {2, Strategy::gap, LbRule::certified, -1, 5, true},
    {3, Strategy::gap, LbRule::certified, -1, 5, true},
    {3, Strategy::random, LbRule::certified, -1, 5, true},
    {3, Strategy::gap, LbRule::blind, -1, 5, true},
    {3, Strategy::gap, LbRule::paper, -1, 5, true},
    {3, Strategy::gap, LbRule::certified, 0, 5, true},
    {3, Strategy::gap, LbRule::certified, 3, 17, false},
    {4, Strategy::gap, LbRule::certified, -1, 5, true},
    {4, Strategy::random, LbRule::certified, 1, 3, false},
    // Refined to the end at depth 5: the node pool runs out.
    {5, Strategy::gap, LbRule::certified, -1, 7, false},
};

AdaptiveOptions options_of(const Setting& s, std::uint64_t seed) {
  AdaptiveOptions o;
  o.depth = s.depth;
  o.strategy = s.strategy;
  o.lb_rule = s.lb_rule;
  o.stored_depth = s.stored_depth;
  o.switch_per_iteration = s.switches;
  o.stop_when_certified = s.stop_when_certified;
  o.initial_original_fraction = s.strategy == Strategy::random ? 0.15 : 0.0;
  o.seed = seed;
  return o;
}

void check_same(const exact::AdaptiveResult& serial, const exact::AdaptiveResult& parallel) {
  CHECK(parallel.action == serial.action);
  CHECK(parallel.certified == serial.certified);
  CHECK(parallel.outcome == serial.outcome);
  CHECK(same(parallel.regret_bound, serial.regret_bound));
  CHECK(parallel.iterations == serial.iterations);
  CHECK(parallel.original_nodes == serial.original_nodes);
  CHECK(parallel.stored_posterior_nodes == serial.stored_posterior_nodes);
  CHECK(parallel.stored_propagated_nodes == serial.stored_propagated_nodes);
  CHECK(parallel.capacity_limited == serial.capacity_limited);
}

void check_same(const Recorder& serial, const Recorder& parallel, int num_actions) {
  REQUIRE(parallel.count() == serial.count());
  const std::size_t n = serial.count() < Recorder::kCapacity ? serial.count() : Recorder::kCapacity;
  int mismatches = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Recorder::Record& s = serial[i];
    const Recorder::Record& p = parallel[i];
    bool equal = p.iteration == s.iteration && p.original_nodes == s.original_nodes && p.switched == s.switched;
    for (int a = 0; a < num_actions; ++a) equal = equal && same(p.ub[a], s.ub[a]) && same(p.lb[a], s.lb[a]);
    if (!equal) ++mismatches;
  }
  CHECK(mismatches == 0);
}

// A pool with its workers' scratch and the switch slots, made before planning.
struct Parallel {
  threads::ThreadPool pool;
  std::unique_ptr<Planner::WorkerScratch[]> scratch;
  std::vector<double> values;
  Planner::Workers workers;

  Parallel(std::size_t n, std::size_t value_doubles)
      : scratch(std::make_unique<Planner::WorkerScratch[]>(n)), values(value_doubles) {
    REQUIRE(pool.start(n) == Status::ok);
    workers = {&pool, {scratch.get(), n}, values};
  }
};

}  // namespace

TEST_CASE("adaptive exact planner: 1, 2, 3 and 8 threads give the serial result bit for bit, without heap") {
  static TabularPomdpArrays<kS, kA, kZ> model;
  static Planner planner;
  auto serial_log = std::make_unique<Recorder>();
  auto parallel_log = std::make_unique<Recorder>();
  std::size_t limited = 0, certified = 0, refined = 0;
  for (int problem = 0; problem < 6; ++problem) {
    CAPTURE(problem);
    if (problem == 0) {
      test::make_tiger(model);
    } else {
      test::make_random(model, problem % 2 == 0 ? kS : 3, problem % 3 == 0 ? 2 : kA, kZ, 200 + problem, 0.95,
                        problem % 2 == 0 ? 0.5 : 0.0);
    }
    const TabularPomdp m = model.view();
    for (const Setting& setting : kSettings) {
      const AdaptiveOptions options = options_of(setting, 300 + static_cast<std::uint64_t>(problem));
      CAPTURE(setting.depth);
      CAPTURE(static_cast<int>(setting.strategy));
      CAPTURE(static_cast<int>(setting.lb_rule));
      CAPTURE(setting.stored_depth);
      serial_log->clear();
      const exact::AdaptiveResult serial = planner.plan(m, options, NoDeadline{}, serial_log.get());
      REQUIRE(serial.outcome != exact::Outcome::invalid);
      if (serial.capacity_limited) ++limited;
      if (serial.certified) ++certified;
      if (serial.iterations > 0) ++refined;
      double serial_ub[kA] = {}, serial_lb[kA] = {};
      for (int a = 0; a < m.num_actions; ++a) {
        serial_ub[a] = planner.root_ub()[static_cast<std::size_t>(a)];
        serial_lb[a] = planner.root_lb()[static_cast<std::size_t>(a)];
      }
      for (const std::size_t n : thread_counts()) {
        CAPTURE(n);
        Parallel parallel(n, Planner::switch_values_doubles(m, options));
        parallel_log->clear();
        exact::AdaptiveResult result;
        {
          test::AllocationGuard guard;
          result = planner.plan(m, options, NoDeadline{}, parallel_log.get(), &parallel.workers);
          CHECK(guard.allocations() == 0);
        }
        check_same(serial, result);
        for (int a = 0; a < m.num_actions; ++a) {
          CHECK(same(planner.root_ub()[static_cast<std::size_t>(a)], serial_ub[a]));
          CHECK(same(planner.root_lb()[static_cast<std::size_t>(a)], serial_lb[a]));
        }
        check_same(*serial_log, *parallel_log, m.num_actions);
      }
    }
  }
  // The cases reach what they are meant to: refinement, certification, and a pool that runs out.
  CHECK(refined > 30);
  CHECK(certified > 10);
  CHECK(limited > 0);
}

TEST_CASE("adaptive exact planner: a parallel workspace that does not fit is refused") {
  static TabularPomdpArrays<kS, kA, kZ> model;
  static Planner planner;
  test::make_tiger(model);
  const TabularPomdp m = model.view();
  AdaptiveOptions options;
  options.depth = 3;
  const std::size_t doubles = Planner::switch_values_doubles(m, options);
  Parallel parallel(3, doubles);
  REQUIRE(planner.plan(m, options, NoDeadline{}, nullptr, &parallel.workers).outcome != exact::Outcome::invalid);
  Planner::Workers too_few_scratch = parallel.workers;
  too_few_scratch.scratch = too_few_scratch.scratch.first(2);
  CHECK(planner.plan(m, options, NoDeadline{}, nullptr, &too_few_scratch).outcome == exact::Outcome::invalid);
  Planner::Workers too_few_values = parallel.workers;
  too_few_values.values = too_few_values.values.first(doubles - 1);
  CHECK(planner.plan(m, options, NoDeadline{}, nullptr, &too_few_values).outcome == exact::Outcome::invalid);
  Planner::Workers no_executor = parallel.workers;
  no_executor.executor = nullptr;
  CHECK(planner.plan(m, options, NoDeadline{}, nullptr, &no_executor).outcome == exact::Outcome::invalid);
}
