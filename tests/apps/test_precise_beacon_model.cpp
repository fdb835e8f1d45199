// The precise beacon model: rewards by status, the wall test on the straight
// segment of a move, the motion noise of each action, the terminal events
// and the absorbing end state, the readings (range, misses, spread) and their
// likelihood, the frontier value, and the conformance kit.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "same_value.hpp"
#include "sextant/model/conformance.hpp"
#include "sextant/precise_beacon/precise_beacon_model.hpp"

using namespace sextant;
using namespace sextant::precise_beacon;

namespace {
using test::same;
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
  CHECK_FALSE(segment_hits_wall(2.5, 0.0, 3.5, 0.0));   // through the gap's centre
  CHECK_FALSE(segment_hits_wall(2.5, 0.2, 4.5, -0.2));  // across the gap, inside it
  CHECK(segment_hits_wall(2.5, 0.3, 3.5, 0.3));         // beside the gap
  CHECK(segment_hits_wall(2.9, 0.0, 3.1, 0.4));         // leaves the gap inside the wall
  CHECK(segment_hits_wall(2.5, 0.5, 4.5, 0.5));         // would jump the wall
  CHECK(segment_hits_wall(3.5, 0.0, 3.5, 0.3));         // a north move inside the passage
  CHECK(segment_hits_wall(3.5, -0.1, 3.5, -0.26));      // a south one
  CHECK_FALSE(segment_hits_wall(0.0, 5.0, 1.0, 5.0));   // far west
  CHECK_FALSE(segment_hits_wall(4.5, 3.0, 5.5, 3.0));   // east of the wall
  CHECK_FALSE(segment_hits_wall(2.0, 0.5, 2.99, 0.5));  // stops short of it
  CHECK(segment_hits_wall(3.0, 0.25, 3.0, 0.25));       // on its corner
  CHECK_FALSE(segment_hits_wall(4.2, 0.1, 3.2, -0.1));  // westward, through the gap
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

TEST_CASE("precise beacon: readings only within range, missed 5% of the time, spread 0.05 with 1% outliers") {
  const PreciseBeaconModel m;
  CHECK(beacon_in_range(2.0, 0.0) == -1);  // the straight route is out of range
  CHECK(beacon_in_range(0.0, 0.0) == -1);
  CHECK(beacon_in_range(3.0, 0.0) == -1);
  CHECK(beacon_in_range(1.5, 1.0) == 0);  // one unit move north of the route
  CHECK(beacon_in_range(1.5, -1.0) == 1);
  CHECK(beacon_in_range(1.5, 0.61) == 0);  // the range's edge, 1.2 m
  CHECK(beacon_in_range(1.5, 0.59) == -1);
  const RandomStream s(5, 9, Purpose::observation);
  for (std::uint32_t i = 0; i < 200; ++i) {
    const Observation z = m.sample_observation(at(0.0, 0.0), kEast, s, i);
    CHECK(z.beacon == -1);
    CHECK(z.status == kActive);
  }
  // The status of the state reached is read exactly.
  CHECK(m.sample_observation(at(3.5, 0.5, kCollided), kEast, s, 0).status == kCollided);
  CHECK(m.sample_observation(at(5.5, 0.0, kReachedGoal), kEast, s, 0).status == kReachedGoal);
  constexpr int kDraws = 40000;
  int misses = 0, outliers = 0, n = 0;
  double sum = 0.0, sum2 = 0.0;
  const double true_dx = 1.6 - kBeaconX[0];
  for (int i = 0; i < kDraws; ++i) {
    const Observation z = m.sample_observation(at(1.6, 1.0), kNorth, s, static_cast<std::uint32_t>(i));
    if (z.beacon < 0) {
      ++misses;
      continue;
    }
    CHECK(z.beacon == 0);
    const double e = z.dx - true_dx;
    if (e > 0.25 || e < -0.25) {  // 5 precise standard deviations
      ++outliers;
      continue;
    }
    sum += e;
    sum2 += e * e;
    ++n;
  }
  const double miss_rate = static_cast<double>(misses) / kDraws;
  CHECK(std::fabs(miss_rate - kMissProbability) < 4.0 * std::sqrt(0.05 * 0.95 / kDraws));
  // An outlier's error on one axis exceeds 0.25 with probability 2 (1 - Phi(0.5)) = 0.617.
  const double p_far = kOutlierProbability * 0.617;
  const double read = static_cast<double>(kDraws - misses);
  CHECK(std::fabs(outliers / read - p_far) < 4.0 * std::sqrt(p_far / read));
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  CHECK(std::fabs(mean) < 4.0 * kReadingStd / std::sqrt(static_cast<double>(n)));
  CHECK(std::fabs(sd / kReadingStd - 1.0) < 0.04);
}

TEST_CASE("precise beacon: the reading's log-likelihood, its constants, its floor and the status") {
  const PreciseBeaconModel m;
  Observation none;
  CHECK(same(m.log_observation(none, at(0.0, 0.0), kEast), 0.0));
  CHECK(std::fabs(m.log_observation(none, at(1.5, 1.0), kEast) - std::log(0.05)) < 1e-15);
  Observation z;
  z.beacon = 0;
  z.dx = 0.03;
  z.dy = -0.8;
  const State x = at(kBeaconX[0] + 0.01, 1.0);  // 0.02 m off the reading in x
  const double e2 = 0.02 * 0.02;
  const double precise =
      std::log(0.95 * 0.99) - std::log(2.0 * std::numbers::pi * 0.05 * 0.05) - 0.5 * e2 / (0.05 * 0.05);
  CHECK(std::fabs(m.log_observation(z, x, kEast) - precise) < 1e-12);
  // 0.6 m off, in range: the outlier's density is the larger.
  const State off = at(kBeaconX[0] + 0.03, 1.6);
  const double outlier = std::log(0.95 * 0.01) - std::log(2.0 * std::numbers::pi * 0.5 * 0.5) - 0.5 * 0.36 / 0.25;
  CHECK(std::fabs(m.log_observation(z, off, kEast) - outlier) < 1e-12);
  // Out of range of the beacon read: the outlier's density of the implied position, and the floor far away.
  const State out = at(0.0, 0.0);
  const double d2 = (0.0 - (kBeaconX[0] + 0.03)) * (0.0 - (kBeaconX[0] + 0.03)) + (0.0 - 1.0) * (0.0 - 1.0);
  CHECK(std::fabs(m.log_observation(z, out, kEast) -
                  (std::log(0.95 * 0.01) - std::log(2.0 * std::numbers::pi * 0.25) - 0.5 * d2 / 0.25)) < 1e-12);
  CHECK(same(m.log_observation(z, at(-20.0, 0.0), kEast), kLogReadingFloor));
  Observation bad = z;
  bad.beacon = 7;
  CHECK(same(m.log_observation(bad, x, kEast), kLogReadingFloor));
  // A status that differs costs far more than any reading, and is finite.
  Observation bump = none;
  bump.status = kCollided;
  CHECK(same(m.log_observation(bump, at(0.0, 0.0), kEast), kLogStatusMismatch));
  CHECK(same(m.log_observation(bump, at(0.0, 0.0, kCollided), kEast), 0.0));
  CHECK(kLogStatusMismatch + kLogReadingPeak < kLogReadingFloor + kLogMiss);
}

TEST_CASE("precise beacon: the frontier value is the east rollout's return, with its margin in the gap") {
  const PreciseBeaconModel m;
  const double g = 0.95;
  // From the start on the axis: four steps, then the goal.
  CHECK(std::fabs(m.terminal_value(at(0.0, 0.0)) - (-1.0 - g - g * g - g * g * g + 100.0 * g * g * g * g)) < 1e-12);
  // 0.2 m off the axis: the rollout meets the wall on its third move.
  CHECK(std::fabs(m.terminal_value(at(0.0, 0.2)) - (-1.0 - g - 100.0 * g * g)) < 1e-12);
  CHECK(std::fabs(m.terminal_value(at(0.0, -0.14)) - m.terminal_value(at(0.0, 0.0))) < 1e-12);
  // In the gap: out in two moves, or the wall at once outside the margin.
  CHECK(std::fabs(m.terminal_value(at(3.5, 0.1)) - (-1.0 + 100.0 * g)) < 1e-12);
  CHECK(same(m.terminal_value(at(3.5, 0.2)), -100.0));
  // East of the wall: the goal in one move, or never (|y| > 1): the step costs for 400 steps.
  CHECK(same(m.terminal_value(at(4.5, 0.5)), 100.0));
  double never = 0.0, gt = 1.0;
  for (int t = 0; t < kMaxRolloutSteps; ++t) {
    never += -gt;
    gt *= g;
  }
  CHECK(std::fabs(m.terminal_value(at(4.5, 1.5)) - never) < 1e-9);
  CHECK(same(m.terminal_value(at(5.5, 0.0, kReachedGoal)), 0.0));
  CHECK(same(m.terminal_value(at(3.5, 0.5, kCollided)), 0.0));
  CHECK(same(m.terminal_value(at(3.5, 0.5, kEnded)), 0.0));
}

TEST_CASE("precise beacon passes the conformance kit") {
  const State states[] = {at(0.0, 0.0),
                          at(-0.5, 0.4),
                          at(1.0, 0.0),
                          at(1.5, 1.0),
                          at(1.5, -1.0),
                          at(1.6, 0.62),
                          at(2.9, 0.0),
                          at(2.9, 0.24),
                          at(3.5, 0.0),
                          at(3.9, -0.2),
                          at(4.5, 0.0),
                          at(4.9, 0.9),
                          at(2.5, 0.3),
                          at(5.5, 0.0, kReachedGoal),
                          at(3.5, 0.5, kCollided),
                          at(3.5, 0.5, kEnded)};
  const model::ConformanceReport r = model::check_conformance(PreciseBeaconModel{}, std::span<const State>(states));
  INFO(r.message);
  CHECK(r.ok());
}
