// The focused planner's bounds are bounds on the full sparse planner's Q on
// the same samples (same C, N, d and seed), so a certified action is the full
// planner's argmax: checked on many seeded problems (beacon, random tabular
// POMDPs, Tiger), with and without the leaf expectation, run to the end and
// cut short by a deadline. Also: planning allocates nothing, with the default
// and the MCU profile.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "focused_matches_full.hpp"
#include "on_mcu.hpp"
#include "sextant/base/random.hpp"
#include "sextant/base/same_value.hpp"
#include "sextant/base/ziggurat.hpp"
#include "sextant/beacon/scenario.hpp"
#include "sextant/pomdp/sample_b0.hpp"
#include "sextant/pomdp/tabular_generative.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_default.hpp"
#include "sextant/sparse/profile_mcu.hpp"
#include "sparse_params.hpp"
#include "tabular_problem.hpp"
#include "test_models.hpp"

using namespace sextant;
using namespace sextant::sparse;
using beacon::BeaconModel;
using beacon::Point2;

using test::check_against_full;
using test::CountdownDeadline;
using test::Tally;

namespace {

using test::sparse_params;

}  // namespace

TEST_CASE("kNormalDrawBound bounds the ziggurat sampler's largest draw") {
  // The tail's largest t comes from the largest u the sampler forms (1 - u = 2^-53).
  const double u = ziggurat::unit(~std::uint64_t{0});
  const double t = -ziggurat::detail::log(1.0 - u) / ziggurat::kTailStart;
  MESSAGE("largest draw " << ziggurat::kTailStart + t);
  CHECK(ziggurat::kTailStart + t < kNormalDrawBound);
  CHECK(ziggurat::kTailStart + t > kNormalDrawBound - 0.01);  // and the bound is not loose
}

// The lower bound's max over blind actions skips the actions whose cheap
// ceiling cannot beat the best so far: the same maximum as computing every
// value, over random values under ceilings from tight to loose (NaN and
// infinite ones included), and fewer values computed when the ceilings are
// tight.
TEST_CASE("greatest_under_ceilings is the maximum of every value, computing fewer") {
  const RandomStream draws(11, 5, Purpose::generic);
  int computed = 0, offered = 0;
  for (std::uint32_t trial = 0; trial < 2000; ++trial) {
    const int count = static_cast<int>(trial % 17);  // 0 .. 16 choices
    double value[16], ceiling[16];
    double expected = -std::numeric_limits<double>::infinity();
    for (int b = 0; b < count; ++b) {
      const auto k = 64 * trial + 4 * static_cast<std::uint32_t>(b);
      value[b] = draws.uniform(k) < 0.05 ? -std::numeric_limits<double>::infinity() : 10.0 * draws.uniform(k + 1) - 5.0;
      // Ceilings from exact (trial % 3 == 0) to loose; some NaN or +infinity.
      const double slack = (trial % 3) * draws.uniform(k + 2);
      const double u = draws.uniform(k + 3);
      ceiling[b] = u < 0.03 ? std::nan("") : (u < 0.06 ? std::numeric_limits<double>::infinity() : value[b] + slack);
      expected = value[b] > expected ? value[b] : expected;
    }
    int calls = 0;
    const double got = greatest_under_ceilings(count, ceiling, [&](int b) {
      ++calls;
      return value[b];
    });
    CHECK(got == expected);
    computed += calls;
    offered += count;
  }
  MESSAGE(computed << " of " << offered << " values computed");
  CHECK(computed < offered * 2 / 3);  // the ceilings do spare work
}

TEST_CASE("focused bounds bracket the full planner's Q on the same samples (beacon)" *
          SEXTANT_SKIP_ON_MCU("builds the DefaultProfile planners on the heap; the MCU case below runs there")) {
  const beacon::Scenario mission = beacon::default_scenario();
  const BeaconModel model(mission.model);
  auto focused = std::make_unique<FocusedSparsePlanner<BeaconModel, DefaultProfile>>();
  auto full = std::make_unique<FullSparsePlanner<BeaconModel, DefaultProfile>>();
  ParticleBelief<Point2, DefaultProfile::kMaxParticles> root;
  const NoDeadline none;
  Tally tally;
  std::uint64_t raising = 0, trials = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    REQUIRE(beacon::sample_initial_belief(mission, 12, seed, root) == Status::ok);
    for (int depth = 1; depth <= 3; ++depth) {
      for (bool le : {false, true}) {
        check_against_full(*focused, *full, model, root, sparse_params(depth, 6, 12, 100 * seed + 7, le), none, tally);
        raising += focused->stats().raising_trials;
        trials += focused->stats().trials;
        const CountdownDeadline soon(static_cast<int>(seed % 5));
        check_against_full(*focused, *full, model, root, sparse_params(depth, 6, 12, 100 * seed + 7, le), soon, tally);
      }
    }
  }
  MESSAGE("beacon: " << tally.certified << " of " << tally.sessions << " sessions certified, " << tally.deadline
                     << " cut short by the deadline; " << raising << " of " << trials
                     << " trials of the sessions run to the end raised the leader");
  CHECK(tally.certified >= tally.sessions / 2);  // the certificate check above is not vacuous
  CHECK(tally.deadline > 0);
  // Trials raise the leader's lower bound and lower its rivals' upper bounds
  // (focused_planner.hpp, root_choice): both kinds run.
  CHECK(raising > 0);
  CHECK(raising < trials);
}

TEST_CASE("focused bounds bracket the full planner's Q on random tabular POMDPs and on Tiger" *
          SEXTANT_SKIP_ON_MCU("builds the DefaultProfile planners on the heap")) {
  auto focused = std::make_unique<FocusedSparsePlanner<TabularGenerative, DefaultProfile>>();
  auto full = std::make_unique<FullSparsePlanner<TabularGenerative, DefaultProfile>>();
  ParticleBelief<int, DefaultProfile::kMaxParticles> root;
  const NoDeadline none;
  Tally tally;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const test::TabularProblem<4, 2, 3> problem(seed, 0.9);
    sample_root_from_b0(problem.storage.view(), 10, seed, root);
    for (int depth = 1; depth <= 3; ++depth) {
      check_against_full(*focused, *full, problem.model, root, sparse_params(depth, 5, 10, seed * 31, false), none,
                         tally);
      const CountdownDeadline soon(static_cast<int>(seed % 4));
      check_against_full(*focused, *full, problem.model, root, sparse_params(depth, 5, 10, seed * 31, false), soon,
                         tally);
    }
  }
  MESSAGE("tabular: " << tally.certified << " of " << tally.sessions << " sessions certified");
  CHECK(tally.certified > 0);

  static const test::TabularProblem<2, 3, 2> tiger(test::kTiger);
  const TabularGenerative& model = tiger.model;
  Tally tiger_tally;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    sample_root_from_b0(tiger.storage.view(), 8, seed, root);
    for (int depth = 1; depth <= 3; ++depth) {
      check_against_full(*focused, *full, model, root, sparse_params(depth, 4, 8, seed, false), none, tiger_tally);
    }
  }
  MESSAGE("Tiger: " << tiger_tally.certified << " of " << tiger_tally.sessions << " sessions certified");
  CHECK(tiger_tally.certified > 0);
}

namespace {

// Two actions that do the same thing, with a state-only reward and an exact
// sensor: the noise is shared between actions and the reading does not use
// its draw, so at depth 1 both actions' leaves are the same doubles and the
// full planner's Q values tie exactly. The focused planner's first bounds on
// a leaf (mean_bounds.hpp) are intervals a few ulps wide, which cannot show a
// tie; it has to evaluate the leaves exactly to certify it.
struct TwinMoves {
  struct State {
    double x = 0.0;
  };
  using Observation = double;
  using Noise = double;
  int num_actions() const { return 2; }
  double discount() const { return 0.9; }
  Noise draw_noise(const RandomStream& stream, std::uint32_t index) const { return stream.normal(index); }
  State apply(const State& s, int, Noise n) const { return {s.x + 0.5 * n}; }
  State step(const State& s, int a, const RandomStream& stream, std::uint32_t index) const {
    return apply(s, a, draw_noise(stream, index));
  }
  Observation sample_observation(const State& s, int, const RandomStream&, std::uint32_t) const { return s.x; }
  double log_observation(Observation z, const State& s, int) const {
    return same_value(z, s.x) ? 0.0 : -std::numeric_limits<double>::infinity();
  }
  double reward(const State& s, int) const { return s.x * s.x < 100.0 ? s.x * s.x : 100.0; }
  bool state_only_reward() const { return true; }
  double max_abs_reward() const { return 100.0; }
};

}  // namespace

TEST_CASE("leaf bounds too wide to show a tie are evaluated exactly" *
          SEXTANT_SKIP_ON_MCU("builds the DefaultProfile planners on the heap")) {
  const TwinMoves model;
  auto focused = std::make_unique<FocusedSparsePlanner<TwinMoves, DefaultProfile>>();
  auto full = std::make_unique<FullSparsePlanner<TwinMoves, DefaultProfile>>();
  ParticleBelief<TwinMoves::State, DefaultProfile::kMaxParticles> root;
  const NoDeadline none;
  Tally tally;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const RandomStream start(seed, 0, Purpose::generic);
    REQUIRE(root.assign_drawn(16, [&](std::size_t i) {
      return TwinMoves::State{2.0 * start.normal(static_cast<std::uint32_t>(i))};
    }) == Status::ok);
    for (int depth = 1; depth <= 3; ++depth) {
      const SparseParams p = sparse_params(depth, 5, 16, seed, false);
      check_against_full(*focused, *full, model, root, p, none, tally);
      if (depth == 1) {
        const auto r = focused->plan(model, root, p);
        INFO("seed " << seed);
        CHECK(r.outcome == Outcome::tie);
        CHECK(r.action == 0);  // the full planner's argmax takes the first of equal values
        CHECK(focused->stats().exact_leaf_nodes == 2);
        CHECK(same_value(r.lb[0], r.ub[1]));
      }
      CHECK(focused->stats().bounded_leaf_nodes > 0);
    }
  }
  CHECK(tally.certified == tally.sessions);
}

TEST_CASE("the MCU-profile focused planner plans the default mission without heap") {
  static FocusedSparsePlanner<BeaconModel, McuProfile> focused;  // static: as on the board
  static FullSparsePlanner<BeaconModel, McuProfile> full;
  const beacon::Scenario mission = beacon::default_scenario();
  const BeaconModel model(mission.model);
  ParticleBelief<Point2, McuProfile::kMaxParticles> root;
  REQUIRE(beacon::sample_initial_belief(mission, 32, 3, root) == Status::ok);
  const NoDeadline none;
  Tally tally;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    check_against_full(focused, full, model, root, sparse_params(3, 8, 32, seed, false), none, tally);
  }
  {
    test::AllocationGuard guard;
    (void)focused.plan(model, root, sparse_params(3, 16, 32, 5, false));
    CHECK(guard.allocations() == 0);
  }
  MESSAGE("MCU: " << tally.certified << " of " << tally.sessions << " sessions certified, workspace " << sizeof(focused)
                  << " bytes");
  CHECK(sizeof(focused) < 256 * 1024);
  SparseParams too_many = sparse_params(3, 17, 32, 1, false);
  CHECK(focused.plan(model, root, too_many).status == Status::invalid_argument);
}
