// The sparse planners give bit-identical results for every number of worker
// threads (core/include/sextant/sparse/workers.hpp): the children of a node
// are tasks whose results land in slots of their own and are summed in child
// order, and every draw is keyed by its node. Compared with the serial planner
// (no workers) for 1, 2, 3 and 8 threads: actions, q, bounds, iterations, node
// counts, the bounds of every iteration and the weight failures; and planning
// with the threads on allocates nothing. The full exact planner splits the
// root's (action, observation) children the same way.
//
// SEXTANT_TEST_THREADS (a compile definition, or the environment variable of
// the same name at run time) adds one more thread count: the aarch64 suite
// runs it with 4 under qemu-aarch64.
#include <doctest/doctest.h>

#include <cstdlib>
#include <memory>
#include <vector>

#include "alloc_guard.hpp"
#include "same_result.hpp"
#include "sextant/beacon/scenario.hpp"
#include "sextant/pomdp/exact_full.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_default.hpp"
#include "sextant/threads/thread_pool.hpp"
#include "test_models.hpp"
#include "thread_counts.hpp"

using namespace sextant;
using namespace sextant::sparse;
using beacon::BeaconModel;
using beacon::Point2;

namespace {

using Full = FullSparsePlanner<BeaconModel, DefaultProfile>;
using Adaptive = AdaptiveSparsePlanner<BeaconModel, DefaultProfile>;
using Root = ParticleBelief<Point2, DefaultProfile::kMaxParticles>;

using test::check_same_result;
using test::same;

using test::thread_counts;

// A pool with its workers' workspaces, made before planning.
template <class Planner>
struct Parallel {
  threads::ThreadPool pool;
  std::unique_ptr<typename Planner::Workers> workers = std::make_unique<typename Planner::Workers>();
  std::unique_ptr<typename Planner::Workers::Slot[]> slots;

  explicit Parallel(std::size_t n) : slots(std::make_unique<typename Planner::Workers::Slot[]>(n)) {
    REQUIRE(pool.start(n) == Status::ok);
    REQUIRE(workers->attach(pool, {slots.get(), n}));
  }
};

struct Case {
  int depth;
  int c;
  int n;
  bool leaf_expectation;
  LbRule lb_rule;
  Strategy strategy;
  int stored_depth;
  std::uint64_t seed;
};

SparseParams params_of(const Case& k) {
  SparseParams p;
  p.depth = k.depth;
  p.obs_samples = k.c;
  p.particles = k.n;
  p.leaf_expectation = k.leaf_expectation;
  p.lb_rule = k.lb_rule;
  p.strategy = k.strategy;
  p.stored_depth = k.stored_depth;
  p.seed = k.seed;
  if (k.strategy == Strategy::random) {
    p.initial_original_fraction = 0.15;
    p.initial_original_depth = 0;
  }
  return p;
}

constexpr Case kCases[] = {
    {1, 6, 10, false, LbRule::certified, Strategy::gap, 0, 11},
    {2, 8, 12, false, LbRule::certified, Strategy::gap, 0, 12},
    {3, 7, 10, false, LbRule::certified, Strategy::gap, 0, 13},
    {3, 7, 10, true, LbRule::certified, Strategy::gap, 0, 14},
    {3, 6, 9, false, LbRule::blind, Strategy::gap, 0, 15},
    {3, 6, 9, false, LbRule::paper, Strategy::random, 0, 16},
    {3, 6, 9, false, LbRule::certified, Strategy::gap, 1, 17},
    {4, 4, 6, false, LbRule::certified, Strategy::gap, 3, 18},
};

}  // namespace

TEST_CASE("full sparse sampling: 1, 2, 3 and 8 threads give the serial result bit for bit, without heap") {
  const beacon::Scenario mission = beacon::default_scenario();
  const BeaconModel model{mission.model};
  Root root;
  REQUIRE(beacon::sample_initial_belief(mission, 12, 5, root) == Status::ok);
  auto planner = std::make_unique<Full>();
  for (const std::size_t threads : thread_counts()) {
    Parallel<Full> parallel(threads);
    for (const Case& k : kCases) {
      CAPTURE(threads);
      CAPTURE(k.depth);
      CAPTURE(k.seed);
      const SparseParams p = params_of(k);
      const NoDeadline none;
      const Full::Result serial = planner->plan(model, root, p);
      const std::uint64_t serial_failures = planner->weight_failures();
      test::AllocationGuard guard;
      const Full::Result result = planner->plan(model, root, p, none, parallel.workers.get());
      CHECK(guard.allocations() == 0);
      check_same_result(serial, result);
      CHECK(planner->weight_failures() == serial_failures);
    }
  }
}

TEST_CASE("adaptive sparse sampling: 1, 2, 3 and 8 threads give the serial result bit for bit, without heap") {
  const beacon::Scenario mission = beacon::default_scenario();
  const BeaconModel model{mission.model};
  Root root;
  REQUIRE(beacon::sample_initial_belief(mission, 12, 5, root) == Status::ok);
  auto planner = std::make_unique<Adaptive>();
  std::vector<Adaptive::Record> serial_records;
  for (const std::size_t threads : thread_counts()) {
    Parallel<Adaptive> parallel(threads);
    for (const Case& k : kCases) {
      CAPTURE(threads);
      CAPTURE(k.depth);
      CAPTURE(k.seed);
      SparseParams p = params_of(k);
      p.stop_at_separation = k.seed % 2 == 0;  // some sessions refine to the end
      const NoDeadline none;
      const Adaptive::Result serial = planner->plan(model, root, p);
      const std::uint64_t serial_failures = planner->weight_failures();
      serial_records.assign(planner->iterations().begin(), planner->iterations().end());
      test::AllocationGuard guard;
      const Adaptive::Result result = planner->plan(model, root, p, none, nullptr, parallel.workers.get());
      CHECK(guard.allocations() == 0);
      check_same_result(serial, result);
      CHECK(planner->weight_failures() == serial_failures);
      REQUIRE(planner->iterations().size() == serial_records.size());
      for (std::size_t i = 0; i < serial_records.size(); ++i) {
        const Adaptive::Record& r = planner->iterations()[i];
        CHECK(r.original_nodes == serial_records[i].original_nodes);
        for (int a = 0; a < serial.num_actions; ++a) {
          CHECK(same(r.ub[a], serial_records[i].ub[a]));
          CHECK(same(r.lb[a], serial_records[i].lb[a]));
        }
      }
    }
  }
}

TEST_CASE("full exact planner: 1, 2, 3 and 8 threads give the serial Q* bit for bit, without heap") {
  // Random POMDPs (some sparse, so that observations of probability 0 occur)
  // and Tiger, whose published values the serial planner is pinned to.
  constexpr int kS = 6, kA = 3, kZ = 4, kDepth = 4;
  static TabularPomdpArrays<kS, kA, kZ> model;
  std::vector<double> storage(exact::full_workspace_doubles(kS, kDepth) * threads::ThreadPool::kMaxWorkers);
  std::vector<double> slots(kA * kZ);
  for (int problem = 0; problem < 7; ++problem) {
    CAPTURE(problem);
    if (problem == 0) {
      test::make_tiger(model);
    } else {
      test::make_random(model, kS, kA, kZ, 100 + problem, 0.95, problem % 2 == 0 ? 0.5 : 0.0);
    }
    const TabularPomdp m = model.view();
    for (int depth = 0; depth <= kDepth; ++depth) {
      CAPTURE(depth);
      const std::size_t doubles = exact::full_workspace_doubles(m.num_states, depth);
      double serial[kA] = {};
      REQUIRE(exact::solve_full(m, depth, serial, std::span<double>(storage.data(), doubles)) == Status::ok);
      for (const std::size_t n : thread_counts()) {
        CAPTURE(n);
        threads::ThreadPool pool;
        REQUIRE(pool.start(n) == Status::ok);
        std::vector<std::span<double>> workspaces;
        for (std::size_t w = 0; w < n; ++w) workspaces.emplace_back(storage.data() + w * doubles, doubles);
        double parallel[kA] = {};
        {
          test::AllocationGuard guard;
          REQUIRE(exact::solve_full(m, depth, parallel, pool, workspaces, slots) == Status::ok);
          CHECK(guard.allocations() == 0);
        }
        for (int a = 0; a < m.num_actions; ++a) CHECK(same(parallel[a], serial[a]));
        // Too few workspaces for the pool's workers, or too few slots: refused.
        if (n > 1) {
          CHECK(exact::solve_full(m, depth, parallel, pool, std::span(workspaces.data(), n - 1), slots) ==
                Status::invalid_argument);
        }
        const auto needed = static_cast<std::size_t>(m.num_actions * m.num_observations);
        CHECK(exact::solve_full(m, depth, parallel, pool, workspaces, std::span(slots.data(), needed - 1)) ==
              Status::invalid_argument);
      }
    }
  }
}

TEST_CASE("the pool runs every task exactly once, on a worker it names") {
  struct Count final : TaskBatch {
    std::vector<int> hits = std::vector<int>(1000, 0);
    std::vector<std::size_t> worker_of = std::vector<std::size_t>(1000, 0);
    void run(std::size_t t, std::size_t w) override {
      ++hits[t];
      worker_of[t] = w;
    }
  };
  for (const std::size_t threads : thread_counts()) {
    threads::ThreadPool pool;
    REQUIRE(pool.start(threads) == Status::ok);
    CHECK(pool.workers() == threads);
    for (int batch = 0; batch < 50; ++batch) {
      Count c;
      pool.run(c, 1000);
      for (std::size_t t = 0; t < 1000; ++t) {
        CHECK(c.hits[t] == 1);
        CHECK(c.worker_of[t] < threads);
      }
    }
  }
  threads::ThreadPool bad;
  CHECK(bad.start(0) == Status::invalid_argument);
  CHECK(bad.start(threads::ThreadPool::kMaxWorkers + 1) == Status::invalid_argument);
  threads::ThreadPool twice;
  REQUIRE(twice.start(2) == Status::ok);
  CHECK(twice.start(2) == Status::invalid_argument);
}
