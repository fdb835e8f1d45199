// BeaconModel::reward_reach, the focused planner's per-step bound
// (sparse/focused_bounds.hpp): every state the model reaches from x in t steps
// has a reward below hi, whatever the actions and the noise, and every state
// reached by repeating the blind action has a reward above lo. Checked on
// sampled states, action sequences and the model's own noise draws, near and
// inside the obstacles and at the goal.
#include <doctest/doctest.h>

#include <cmath>

#include "sextant/base/random.hpp"
#include "sextant/beacon/scenario.hpp"

using namespace sextant;
using beacon::BeaconModel;
using beacon::Point2;

TEST_CASE("beacon reward_reach brackets the rewards of every reachable state") {
  const beacon::Scenario mission = beacon::default_scenario();
  const BeaconModel model(mission.model);
  const RandomStream starts(5, 1, Purpose::generic);
  int checked = 0, in_obstacle = 0;
  for (std::uint32_t s = 0; s < 400; ++s) {
    const Point2 x{-1.0 + 7.0 * starts.uniform(2 * s), -1.0 + 7.0 * starts.uniform(2 * s + 1)};
    for (int steps = 1; steps <= 3; ++steps) {
      for (int blind = 0; blind < model.num_actions(); ++blind) {
        const sparse::RewardReach r = model.reward_reach(x, steps, blind);
        for (std::uint32_t trial = 0; trial < 8; ++trial) {
          const RandomStream noise(9,
                                   (static_cast<std::uint64_t>(s) << 16) | (trial << 4) | static_cast<unsigned>(steps),
                                   Purpose::transition);
          Point2 any = x, repeated = x;
          for (int t = 0; t < steps; ++t) {
            const int a = static_cast<int>(noise.below(1000 + static_cast<std::uint32_t>(t), 4));
            any = model.step(any, a, noise, static_cast<std::uint32_t>(t));
            repeated = model.step(repeated, blind, noise, static_cast<std::uint32_t>(100 + t));
          }
          CHECK(model.reward(any, 0) <= r.hi);
          CHECK(model.reward(repeated, 0) <= r.hi);
          CHECK(model.reward(repeated, 0) >= r.lo);
          in_obstacle += model.in_obstacle(repeated) ? 1 : 0;
          ++checked;
        }
      }
    }
  }
  MESSAGE(checked << " reachable states checked, " << in_obstacle << " of them inside an obstacle");
  CHECK(in_obstacle > 0);  // the penalty side of lo is exercised
  // The extreme noise: every axis at the draw bound, for one step.
  const Point2 x{4.0, 4.0};
  const sparse::RewardReach r = model.reward_reach(x, 1, 0);
  const double sigma = 0.1;
  for (double nx : {-sparse::kNormalDrawBound, sparse::kNormalDrawBound}) {
    for (double ny : {-sparse::kNormalDrawBound, sparse::kNormalDrawBound}) {
      const Point2 y = model.apply(x, 0, {nx, ny});
      CHECK(y.x == doctest::Approx(x.x + 1.0 + sigma * nx));
      CHECK(model.reward(y, 0) >= r.lo);
      CHECK(model.reward(y, 0) <= r.hi);
    }
  }
}

// The batch forms the focused planner calls give the very extremes of the
// per-state hook: the same doubles, over sets of states spread over the map,
// obstacles and goal included (a cheaper bound would change the planner's
// numbers; a tighter one would break its certificate).
TEST_CASE("beacon reward_reach's batch extremes equal the extremes of the per-state bounds") {
  const beacon::Scenario mission = beacon::default_scenario();
  const BeaconModel model(mission.model);
  const RandomStream draws(7, 3, Purpose::generic);
  Point2 xs[50];
  for (std::uint32_t set = 0; set < 200; ++set) {
    const std::size_t n = 1 + set % 50;
    // Sets spread over the whole map, and tight ones around one point.
    const double spread = set % 2 == 0 ? 7.0 : 0.3;
    const double cx = -1.0 + 7.0 * draws.uniform(4 * set), cy = -1.0 + 7.0 * draws.uniform(4 * set + 1);
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::uint32_t>(1000 + 100 * set + 2 * i);
      xs[i] = {cx + spread * (draws.uniform(k) - 0.5), cy + spread * (draws.uniform(k + 1) - 0.5)};
    }
    if (set == 7) xs[0] = mission.model.goal;
    for (int steps = 1; steps <= 3; ++steps) {
      double hi = -1e300;
      for (std::size_t i = 0; i < n; ++i) hi = std::fmax(hi, model.reward_reach(xs[i], steps, 0).hi);
      CHECK(model.reward_reach_greatest_hi(xs, n, steps) == hi);
      for (int blind = 0; blind < model.num_actions(); ++blind) {
        double lo = 1e300;
        for (std::size_t i = 0; i < n; ++i) lo = std::fmin(lo, model.reward_reach(xs[i], steps, blind).lo);
        CHECK(model.reward_reach_least_lo(xs, n, steps, blind) == lo);
      }
    }
  }
}
