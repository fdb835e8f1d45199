// The precise beacon model: rewards by status, the wall test on the straight
// segment of a move, the motion noise of each action, the terminal events
// and the absorbing end state, the readings (range, misses, spread) and their
// likelihood, the frontier value, and the conformance kit.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "sextant/model/conformance.hpp"
#include "sextant/precise_beacon/precise_beacon_model.hpp"

using namespace sextant;
using namespace sextant::precise_beacon;

namespace {
bool same(double x, double y) { return !(x < y) && !(x > y); }
State at(double x, double y, std::int32_t status = kActive) {
  State s;
  s.x = x;
  s.y = y;
  s.status = status;
  return s;
}
}  // namespace

TEST_CASE("precise beacon: sizes, discount and a reward by status") {
  const PreciseBeaconModel m;
  CHECK(m.num_actions() == 9);
  CHECK(same(m.discount(), 0.95));
  CHECK(m.state_only_reward());
  CHECK(same(m.max_abs_reward(), 100.0));
  for (int a = 0; a < kNumActions; ++a) {
    CHECK(same(m.reward(at(0.0, 0.0), a), -1.0));
    CHECK(same(m.reward(at(5.5, 0.0, kReachedGoal), a), 100.0));
    CHECK(same(m.reward(at(3.5, 0.5, kCollided), a), -100.0));
    CHECK(same(m.reward(at(3.5, 0.5, kEnded), a), 0.0));
  }
}

TEST_CASE("precise beacon: the wall is hit when a move's segment touches it outside the gap") {
  CHECK_FALSE(segment_hits_wall(2.5, 0.0, 3.5, 0.0));    // through the gap's centre
  CHECK_FALSE(segment_hits_wall(2.5, 0.2, 4.5, -0.2));   // across the gap, inside it
  CHECK(segment_hits_wall(2.5, 0.3, 3.5, 0.3));          // beside the gap
  CHECK(segment_hits_wall(2.9, 0.0, 3.1, 0.4));          // leaves the gap inside the wall
  CHECK(segment_hits_wall(2.5, 0.5, 4.5, 0.5));          // would jump the wall
  CHECK(segment_hits_wall(3.5, 0.0, 3.5, 0.3));          // a north move inside the passage
  CHECK(segment_hits_wall(3.5, -0.1, 3.5, -0.26));       // a south one
  CHECK_FALSE(segment_hits_wall(0.0, 5.0, 1.0, 5.0));    // far west
  CHECK_FALSE(segment_hits_wall(4.5, 3.0, 5.5, 3.0));    // east of the wall
  CHECK_FALSE(segment_hits_wall(2.0, 0.5, 2.99, 0.5));   // stops short of it
  CHECK(segment_hits_wall(3.0, 0.25, 3.0, 0.25));        // on its corner
  CHECK_FALSE(segment_hits_wall(4.2, 0.1, 3.2, -0.1));   // westward, through the gap
}

TEST_CASE("precise beacon: moves, their noise, and the terminal events") {
  const PreciseBeaconModel m;
  const sparse::NormalPair n{1.0, -2.0};
  const State e = m.apply(at(0.0, 0.0), kEast, n);
  CHECK(same(e.x, 1.0 + kNoisePerMetre));
  CHECK(same(e.y, -2.0 * kNoisePerMetre));
  CHECK(e.status == kActive);
  const State s = m.apply(at(0.0, 0.0), kSmallNorth, n);
  CHECK(same(s.x, kNoisePerMetre * kSmallStep));
  CHECK(same(s.y, kSmallStep - 2.0 * kNoisePerMetre * kSmallStep));
  const State w = m.apply(at(1.0, 1.0), kWest, sparse::NormalPair{0.0, 0.0});
  CHECK(same(w.x, 0.0));
  CHECK(same(w.y, 1.0));
  const State stay = m.apply(at(1.25, -0.5), kStay, n);  // staying does not move
  CHECK(same(stay.x, 1.25));
  CHECK(same(stay.y, -0.5));
  // Into the wall beside the gap, then the end state; into the goal, then the end state.
  const State hit = m.apply(at(2.5, 0.5), kEast, sparse::NormalPair{0.0, 0.0});
  CHECK(hit.status == kCollided);
  const State goal = m.apply(at(4.5, 0.0), kEast, sparse::NormalPair{0.0, 0.0});
  CHECK(goal.status == kReachedGoal);
  for (int a = 0; a < kNumActions; ++a) {
    CHECK(m.apply(hit, a, n).status == kEnded);
    CHECK(m.apply(goal, a, n).status == kEnded);
    const State end = m.apply(m.apply(goal, a, n), a, n);
    CHECK(end.status == kEnded);
    CHECK(PreciseBeaconModel::terminal(end));
  }
  CHECK_FALSE(PreciseBeaconModel::terminal(goal));
  // Through the gap and out of it east, not yet in the goal: still active.
  CHECK(m.apply(at(3.2, 0.0), kEast, sparse::NormalPair{0.0, 0.0}).status == kActive);
  // A move that ends in the goal but touched the wall on the way is a collision.
  const State through = m.apply(at(3.9, 0.24), kEast, sparse::NormalPair{2.0, 3.0});
  CHECK(in_goal(through.x, through.y));
  CHECK(through.status == kCollided);
  CHECK(m.apply(at(3.9, 0.1), kEast, sparse::NormalPair{2.0, 3.0}).status == kReachedGoal);
}

TEST_CASE("precise beacon: readings only within range, missed 5% of the time, spread 0.05") {
  const PreciseBeaconModel m;
  CHECK(beacon_in_range(2.0, 0.0) == -1);  // the straight route is out of range
  CHECK(beacon_in_range(3.0, 0.0) == -1);
  CHECK(beacon_in_range(2.0, 1.0) == 0);
  CHECK(beacon_in_range(2.0, -1.0) == 1);
  CHECK(beacon_in_range(2.0, 0.3) == 0);  // 1.2 m from the north beacon: on the edge
  const RandomStream s(5, 9, Purpose::observation);
  for (std::uint32_t i = 0; i < 200; ++i) CHECK(m.sample_observation(at(0.0, 0.0), kEast, s, i).beacon == -1);
  constexpr int kDraws = 20000;
  int misses = 0;
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int i = 0; i < kDraws; ++i) {
    const Observation z = m.sample_observation(at(2.1, 1.0), kNorth, s, static_cast<std::uint32_t>(i));
    if (z.beacon < 0) {
      ++misses;
      continue;
    }
    CHECK(z.beacon == 0);
    sum += z.dx;
    sum2 += z.dx * z.dx;
    ++n;
  }
  const double miss_rate = static_cast<double>(misses) / kDraws;
  CHECK(std::fabs(miss_rate - kMissProbability) < 4.0 * std::sqrt(0.05 * 0.95 / kDraws));
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  CHECK(std::fabs(mean - 0.1) < 4.0 * kReadingStd / std::sqrt(static_cast<double>(n)));
  CHECK(std::fabs(sd / kReadingStd - 1.0) < 0.03);
}

TEST_CASE("precise beacon: the reading's log-likelihood, its constants and its floor") {
  const PreciseBeaconModel m;
  const Observation none;
  CHECK(same(m.log_observation(none, at(0.0, 0.0), kEast), 0.0));
  CHECK(std::fabs(m.log_observation(none, at(2.0, 1.0), kEast) - std::log(0.05)) < 1e-15);
  Observation z;
  z.beacon = 0;
  z.dx = 0.03;
  z.dy = -0.5;
  const double ex = 0.03 - 0.01, ey = 0.0;
  const double expected =
      std::log(0.95) - std::log(2.0 * std::numbers::pi * 0.05 * 0.05) - 0.5 * (ex * ex + ey * ey) / (0.05 * 0.05);
  CHECK(std::fabs(m.log_observation(z, at(2.01, 1.0), kEast) - expected) < 1e-12);
  CHECK(same(m.log_observation(z, at(2.0, 1.6), kEast), kLogReadingFloor));  // far off: the floor
  CHECK(same(m.log_observation(z, at(0.0, 0.0), kEast), kLogReadingFloor));  // out of range
  CHECK(same(m.log_observation(z, at(2.0, -1.0), kEast), kLogReadingFloor));  // the other beacon's range
}

TEST_CASE("precise beacon: the frontier value is the known, noise-free route's return") {
  const PreciseBeaconModel m;
  CHECK(steps_to_goal(at(0.0, 0.0)) == 5);
  CHECK(steps_to_goal(at(2.0, 1.0)) == 4);   // 1 south, 3 east
  CHECK(steps_to_goal(at(3.5, 0.1)) == 2);   // in the gap: east only
  CHECK(steps_to_goal(at(4.5, 2.5)) == 2);   // 0.5 east and 1.5 south: 2 rounded up
  CHECK(steps_to_goal(at(4.9, 0.0)) == 1);
  CHECK(steps_to_goal(at(1e300, 1e300)) == kMaxRouteSteps);
  CHECK(same(m.terminal_value(at(4.9, 0.0)), 100.0));
  CHECK(std::fabs(m.terminal_value(at(0.0, 0.0)) - (-1.0 - 0.95 - 0.95 * 0.95 - 0.95 * 0.95 * 0.95 +
                                                   100.0 * 0.95 * 0.95 * 0.95 * 0.95)) < 1e-12);
  CHECK(same(m.terminal_value(at(5.5, 0.0, kReachedGoal)), 0.0));
  CHECK(same(m.terminal_value(at(3.5, 0.5, kCollided)), 0.0));
  CHECK(same(m.terminal_value(at(3.5, 0.5, kEnded)), 0.0));
}

TEST_CASE("precise beacon passes the conformance kit") {
  const State states[] = {at(0.0, 0.0),  at(-0.5, 0.4), at(2.0, 0.0),  at(2.0, 1.0),
                          at(2.0, -1.0), at(2.1, 0.3),  at(2.9, 0.0),  at(2.9, 0.24),
                          at(3.5, 0.0),  at(3.9, -0.2), at(4.5, 0.0),  at(4.9, 0.9),
                          at(2.5, 0.3),  at(5.5, 0.0, kReachedGoal), at(3.5, 0.5, kCollided),
                          at(3.5, 0.5, kEnded)};
  const model::ConformanceReport r = model::check_conformance(PreciseBeaconModel{}, std::span<const State>(states));
  INFO(r.message);
  CHECK(r.ok());
}
