// The focused planner gives bit-identical results for every number of worker
// threads: an expansion's C children (or C exact leaves) are the tasks of one
// batch, each writing its own pool node or slot, and the leaves are summed in
// child order (core/include/sextant/sparse/focused_planner.hpp). Compared
// with the serial planner (no workers) for 1, 2, 3 and 8 threads, on beacon
// and on random tabular POMDPs, with and without leaf expectation, to
// completion and cut short after a fixed number of deadline reads (a limit on
// the trials that reads no clock), and with one child per expansion, where a
// trial can enter the child the previous batch built last: the result, its
// bounds, the trial and node counts and the weight failures; and planning
// with the threads on allocates nothing.
//
// SEXTANT_TEST_THREADS (the environment variable) adds one more thread count:
// the aarch64 suite runs it with 4 under qemu-aarch64.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include "alloc_guard.hpp"
#include "countdown_deadline.hpp"
#include "same_result.hpp"
#include "sextant/beacon/scenario.hpp"
#include "sextant/pomdp/sample_b0.hpp"
#include "sextant/pomdp/tabular_generative.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sextant/sparse/profile_default.hpp"
#include "sextant/threads/thread_pool.hpp"
#include "sparse_params.hpp"
#include "tabular_problem.hpp"
#include "thread_counts.hpp"

using namespace sextant;
using namespace sextant::sparse;
using beacon::BeaconModel;
using beacon::Point2;

namespace {

using test::CountdownDeadline;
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

struct Tally {
  int sessions = 0, certified = 0, cut_short = 0;
  std::uint64_t expansions = 0;
};

// One session on `parallel` and one serially, from the same root and
// parameters, with the same countdown (0: none); every field equal. The
// parallel session comes first, so that whatever the planner's engine holds
// from the session before is another session's (a level the parallel path
// failed to leave as the serial loop does would not hold the right posterior
// by chance).
template <class Planner, class Model, class Belief>
void check_session(Planner& planner, Parallel<Planner>& parallel, const Model& model, const Belief& root,
                   const SparseParams& p, int polls, Tally& tally) {
  const NoDeadline none;
  const CountdownDeadline parallel_deadline(polls);
  typename Planner::Result result;
  {
    test::AllocationGuard guard;
    result = planner.plan(model, root, p, polls > 0 ? static_cast<const Deadline&>(parallel_deadline) : none,
                          parallel.workers.get());
    CHECK(guard.allocations() == 0);
  }
  const FocusedStats stats = planner.stats();
  const std::uint64_t failures = planner.weight_failures();

  const CountdownDeadline serial_deadline(polls);
  const typename Planner::Result serial =
      polls > 0 ? planner.plan(model, root, p, serial_deadline) : planner.plan(model, root, p, none);
  const FocusedStats serial_stats = planner.stats();
  const std::uint64_t serial_failures = planner.weight_failures();
  test::check_same_result(serial, result);
  CHECK(stats.trials == serial_stats.trials);
  CHECK(stats.raising_trials == serial_stats.raising_trials);
  CHECK(stats.expanded_nodes == serial_stats.expanded_nodes);
  CHECK(stats.exact_leaf_nodes == serial_stats.exact_leaf_nodes);
  CHECK(stats.bounded_leaf_nodes == serial_stats.bounded_leaf_nodes);
  CHECK(stats.opened_posteriors == serial_stats.opened_posteriors);
  CHECK(failures == serial_failures);
  ++tally.sessions;
  tally.certified += serial.certified ? 1 : 0;
  tally.cut_short += serial.outcome == Outcome::deadline ? 1 : 0;
  tally.expansions += serial_stats.expanded_nodes;
}

using test::sparse_params;

// The sessions compared are not trivial: most run expansions, some end
// certified and some are cut short.
void check_tally(const Tally& t) {
  MESSAGE(t.sessions << " sessions, " << t.certified << " certified, " << t.cut_short << " cut short, " << t.expansions
                     << " expansions");
  CHECK(t.certified > 0);
  CHECK(t.cut_short > 0);
  CHECK(t.expansions > static_cast<std::uint64_t>(t.sessions));
}

}  // namespace

TEST_CASE(
    "focused sparse sampling on beacon: 1, 2, 3 and 8 threads give the serial result bit for bit, "
    "without heap") {
  using Focused = FocusedSparsePlanner<BeaconModel, DefaultProfile>;
  const beacon::Scenario mission = beacon::default_scenario();
  const BeaconModel model{mission.model};
  ParticleBelief<Point2, DefaultProfile::kMaxParticles> root;
  auto planner = std::make_unique<Focused>();
  for (const std::size_t threads : thread_counts()) {
    CAPTURE(threads);
    Parallel<Focused> parallel(threads);
    Tally tally;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      REQUIRE(beacon::sample_initial_belief(mission, 12, seed, root) == Status::ok);
      for (int depth = 1; depth <= 3; ++depth) {
        for (const bool le : {false, true}) {
          CAPTURE(seed);
          CAPTURE(depth);
          CAPTURE(le);
          const SparseParams p = sparse_params(depth, 7, 12, 100 * seed + 3, le);
          check_session(*planner, parallel, model, root, p, 0, tally);
          check_session(*planner, parallel, model, root, p, static_cast<int>(2 + seed), tally);
        }
      }
    }
    check_tally(tally);
  }
}

TEST_CASE(
    "focused sparse sampling on random tabular POMDPs: 1, 2, 3 and 8 threads give the serial result bit "
    "for bit, without heap") {
  using Focused = FocusedSparsePlanner<TabularGenerative, DefaultProfile>;
  auto planner = std::make_unique<Focused>();
  ParticleBelief<int, DefaultProfile::kMaxParticles> root;
  for (const std::size_t threads : thread_counts()) {
    CAPTURE(threads);
    Parallel<Focused> parallel(threads);
    Tally tally;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const test::TabularProblem<4, 2, 3> problem(seed, 0.9);
      sample_root_from_b0(problem.storage.view(), 10, seed, root);
      for (int depth = 1; depth <= 3; ++depth) {
        for (const bool le : {false, true}) {
          CAPTURE(seed);
          CAPTURE(depth);
          CAPTURE(le);
          const SparseParams p = sparse_params(depth, 5, 10, seed * 31, le);
          check_session(*planner, parallel, problem.model, root, p, 0, tally);
          check_session(*planner, parallel, problem.model, root, p, static_cast<int>(1 + seed % 3), tally);
        }
      }
    }
    check_tally(tally);
  }
}

TEST_CASE(
    "focused sparse sampling with one child per expansion: the next trial may enter the last child built, "
    "on every thread count") {
  // With C = 1 and two particles a trial sometimes descends straight into
  // the child the previous trial's batch built last, whose posterior the
  // planner's engine must then hold as the serial loop leaves it (seed 28 at
  // d = 2 is one such session).
  using Focused = FocusedSparsePlanner<BeaconModel, DefaultProfile>;
  const beacon::Scenario mission = beacon::default_scenario();
  const BeaconModel model{mission.model};
  ParticleBelief<Point2, DefaultProfile::kMaxParticles> root;
  auto planner = std::make_unique<Focused>();
  for (const std::size_t threads : thread_counts()) {
    CAPTURE(threads);
    Parallel<Focused> parallel(threads);
    Tally tally;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      REQUIRE(beacon::sample_initial_belief(mission, 30, seed, root) == Status::ok);
      for (int depth = 2; depth <= 4; ++depth) {
        CAPTURE(seed);
        CAPTURE(depth);
        check_session(*planner, parallel, model, root, sparse_params(depth, 1, 2, seed * 7 + 1, false), 0, tally);
      }
    }
    CHECK(tally.certified > 0);
  }
}
