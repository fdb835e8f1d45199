#pragma once
// Precise beacon navigation (docs/precise-beacon.md): a beacon mission in
// which localisation decides the outcome. The robot starts west of a wall,
// unsure of its position, and must pass a narrow gap in the wall to reach
// the goal east of it. Its beacons are readable only within a short range,
// and none is in range of the straight route to the gap: a robot that goes
// straight meets the gap with its start uncertainty and hits the wall about
// half the time; one that detours to read a beacon knows where it is, lines
// up with small moves and passes. The robot also knows whether it has hit
// the wall or reached the goal (the observation carries the status).
//
// Terminal events: the model interface has no terminal flag, so the state
// carries a status. Reaching the goal or hitting the wall sets a one-step
// status whose state pays +100 or -100; its successor under every action is
// the absorbing end state, worth 0. So the reward depends on the state only
// (state_only_reward), and an event of the transition into depth d is paid
// at depth d of a planner's tree.
//
// Determinism: the likelihood and the geometry use only +, -, *, / and
// comparisons on doubles, with the logarithms as literal constants, so the
// particle weights are the same bits on every target.
#include <cstddef>
#include <cstdint>

#include "sextant/base/random.hpp"
#include "sextant/model/generative_model.hpp"
#include "sextant/sparse/draws.hpp"

namespace sextant::precise_beacon {

// Actions: unit moves (1 m), small moves (0.25 m), and staying put.
inline constexpr int kEast = 0, kNorth = 1, kWest = 2, kSouth = 3;
inline constexpr int kSmallEast = 4, kSmallNorth = 5, kSmallWest = 6, kSmallSouth = 7;
inline constexpr int kStay = 8;
inline constexpr int kNumActions = 9;
inline constexpr double kSmallStep = 0.25;

// Motion noise per axis, as a standard deviation per metre moved: a unit move
// drifts by N(0, 0.05^2) on each axis, a small move by a quarter of that, and
// staying does not move at all. Small moves are how a localised robot lines up.
inline constexpr double kNoisePerMetre = 0.05;

// The wall fills 3 <= x <= 4 except the gap |y| < 0.25: a passage 1 m long and
// 0.5 m wide. It extends without end to the north and the south.
inline constexpr double kWallWest = 3.0;
inline constexpr double kWallEast = 4.0;
inline constexpr double kGapHalfWidth = 0.25;

// The goal: the box x >= 5, |y| <= 1 east of the wall.
inline constexpr double kGoalWest = 5.0;
inline constexpr double kGoalHalfHeight = 1.0;

// The start: N((0, 0), 0.4^2 I) about the gap's axis.
inline constexpr double kStartX = 0.0;
inline constexpr double kStartY = 0.0;
inline constexpr double kStartStd = 0.4;

// Two beacons, north and south of the approach and 1.5 m short of the wall,
// readable within 1.2 m: the straight route along y = 0 passes 1.8 m from
// each, out of range; one unit move north (or south) from x = 1 or 2 brings
// the robot within 1 m of one, far enough from the wall that the detour and
// the way back to the axis cannot touch it.
inline constexpr std::size_t kNumBeacons = 2;
inline constexpr double kBeaconX[kNumBeacons] = {1.5, 1.5};
inline constexpr double kBeaconY[kNumBeacons] = {1.8, -1.8};
inline constexpr double kBeaconRange = 1.2;
inline constexpr double kBeaconRange2 = kBeaconRange * kBeaconRange;

// The reading: the robot's position relative to the beacon, missed (no
// reading) with probability 0.05 in range. A reading is precise, N(0, 0.05^2)
// per axis, except for one in a hundred, an outlier with N(0, 0.5^2) per
// axis (a reflection, a multipath echo).
inline constexpr double kReadingStd = 0.05;
inline constexpr double kOutlierStd = 0.5;
inline constexpr double kMissProbability = 0.05;
inline constexpr double kOutlierProbability = 0.01;
inline constexpr double kInvReadingVar = 1.0 / (kReadingStd * kReadingStd);
inline constexpr double kInvOutlierVar = 1.0 / (kOutlierStd * kOutlierStd);
inline constexpr double kLogMiss = -2.995732273553991;  // log 0.05
// log(0.95 * 0.99) - log(2 pi 0.05^2) and log(0.95 * 0.01) - log(2 pi 0.5^2):
// the log densities of the two kinds of reading at zero error.
inline constexpr double kLogReadingPeak = 4.092243850457584;
inline constexpr double kLogOutlierPeak = -5.1080461856650965;
// The log-likelihood of a reading is the larger of the two kinds' log
// densities (the log of their mixture to within log 2, without libm), and at
// least this floor. The outlier kind is also allowed from a state that is out
// of the beacon's range: then a reading that no particle predicts still pulls
// the particles towards the position it implies, rather than leaving every
// weight equal (a filter of 50 particles would otherwise lose a robot that is
// two standard deviations from its belief). The floor bounds the weights of
// particles far from every reading.
inline constexpr double kLogReadingFloor = -30.0;
// The log-likelihood added when the observed status is not the state's: far
// below any reading's, and finite (a false bump of tiny probability), so that
// a particle set in which every particle disagrees keeps its weights.
inline constexpr double kLogStatusMismatch = -60.0;

// Rewards: +100 for the goal, -100 for the wall, -1 for every other step.
inline constexpr double kGoalReward = 100.0;
inline constexpr double kCollisionReward = -100.0;
inline constexpr double kStepReward = -1.0;
inline constexpr double kDiscount = 0.95;

// The status of a state.
inline constexpr std::int32_t kActive = 0;
inline constexpr std::int32_t kReachedGoal = 1;  // pays kGoalReward, then ends
inline constexpr std::int32_t kCollided = 2;     // pays kCollisionReward, then ends
inline constexpr std::int32_t kEnded = 3;        // absorbing, worth nothing

// A position and its status: plain bytes, no padding (the conformance kit
// compares states byte for byte).
struct State {
  double x = 0.0;
  double y = 0.0;
  std::int32_t status = kActive;
  std::int32_t reserved = 0;
};

// A reading: the relative position (x - b) and which beacon b; beacon = -1
// is "no reading", with dx = dy = 0. And the status of the state reached:
// the robot knows whether it has hit the wall or reached the goal (a bump
// switch, the goal's marker), so its filter drops the particles that would
// have hit the wall when it did not.
struct Observation {
  double dx = 0.0;
  double dy = 0.0;
  std::int32_t beacon = -1;
  std::int32_t status = kActive;
};

// The beacon in range of (x, y), or -1. The beacons' ranges do not overlap.
constexpr int beacon_in_range(double x, double y) {
  for (std::size_t b = 0; b < kNumBeacons; ++b) {
    const double dx = x - kBeaconX[b], dy = y - kBeaconY[b];
    if (dx * dx + dy * dy <= kBeaconRange2) return static_cast<int>(b);
  }
  return -1;
}

// Whether the straight segment from (x0, y0) to (x1, y1) touches the wall:
// the part of it with kWallWest <= x <= kWallEast, if any, must stay inside
// the gap. y is linear along the segment, so its extremes on that part are
// at the part's ends.
constexpr bool segment_hits_wall(double x0, double y0, double x1, double y1) {
  const double dx = x1 - x0;
  double lo = 0.0, hi = 1.0;
  if (dx < 1e-12 && dx > -1e-12) {
    if (x0 < kWallWest || x0 > kWallEast) return false;
  } else {
    const double tw = (kWallWest - x0) / dx, te = (kWallEast - x0) / dx;
    const double t_min = tw < te ? tw : te, t_max = tw < te ? te : tw;
    lo = t_min > 0.0 ? t_min : 0.0;
    hi = t_max < 1.0 ? t_max : 1.0;
    if (lo > hi) return false;
  }
  const double dy = y1 - y0;
  const double ya = y0 + lo * dy, yb = y0 + hi * dy;
  const double y_max = ya > yb ? ya : yb, y_min = ya > yb ? yb : ya;
  return y_max >= kGapHalfWidth || y_min <= -kGapHalfWidth;
}

constexpr bool in_goal(double x, double y) { return x >= kGoalWest && y <= kGoalHalfHeight && y >= -kGoalHalfHeight; }

// The move of action a (metres, east and north).
constexpr double move_x(int a) {
  switch (a) {
    case kEast: return 1.0;
    case kWest: return -1.0;
    case kSmallEast: return kSmallStep;
    case kSmallWest: return -kSmallStep;
    default: return 0.0;
  }
}
constexpr double move_y(int a) {
  switch (a) {
    case kNorth: return 1.0;
    case kSouth: return -1.0;
    case kSmallNorth: return kSmallStep;
    case kSmallSouth: return -kSmallStep;
    default: return 0.0;
  }
}
// The motion noise's standard deviation per axis under action a.
constexpr double motion_std(int a) {
  if (a == kStay) return 0.0;
  return a < kSmallEast ? kNoisePerMetre : kNoisePerMetre * kSmallStep;
}

class PreciseBeaconModel {
 public:
  using State = precise_beacon::State;
  using Observation = precise_beacon::Observation;
  using Noise = sparse::NormalPair;  // the motion noise, in standard units

  constexpr int num_actions() const { return kNumActions; }
  constexpr double discount() const { return kDiscount; }
  constexpr bool state_only_reward() const { return true; }
  constexpr double max_abs_reward() const { return kGoalReward; }

  Noise draw_noise(const RandomStream& stream, std::uint32_t index) const { return sparse::normal_pair(stream, index); }

  // Active: move by a plus the noise; the wall is hit if the straight segment
  // of the move touches it (a unit move cannot jump it), the goal is reached
  // if the move ends in the goal box without touching the wall. An event
  // state moves on to the end state; the end state stays.
  constexpr State apply(const State& x, int a, const Noise& n) const {
    State next = x;
    if (x.status != kActive) {
      next.status = kEnded;
      return next;
    }
    const double s = motion_std(a);
    next.x = x.x + move_x(a) + s * n.first;
    next.y = x.y + move_y(a) + s * n.second;
    if (segment_hits_wall(x.x, x.y, next.x, next.y)) {
      next.status = kCollided;
    } else if (in_goal(next.x, next.y)) {
      next.status = kReachedGoal;
    }
    return next;
  }

  State step(const State& x, int a, const RandomStream& stream, std::uint32_t index) const {
    return apply(x, a, draw_noise(stream, index));
  }

  // In range of a beacon: its relative position plus N(0, 0.05^2 I) (or an
  // outlier's N(0, 0.5^2 I)), or no reading with probability 0.05. Out of
  // range: no reading. The status does
  // not matter (the sensor sees where the robot is).
  Observation sample_observation(const State& x_next, int /*a*/, const RandomStream& stream,
                                 std::uint32_t index) const {
    Observation z;
    z.status = x_next.status;
    const int b = beacon_in_range(x_next.x, x_next.y);
    if (b < 0) return z;
    const RandomStream draws = stream.derive(index, 0x9EC15Eu);
    if (draws.uniform(0) < kMissProbability) return z;
    const double spread = draws.uniform(2) < kOutlierProbability ? kOutlierStd : kReadingStd;
    const auto n = draws.normal_pair(1);
    z.beacon = b;
    z.dx = x_next.x - kBeaconX[static_cast<std::size_t>(b)] + spread * n[0];
    z.dy = x_next.y - kBeaconY[static_cast<std::size_t>(b)] + spread * n[1];
    return z;
  }

  // log O(z | x'): no reading is certain out of range and has probability
  // 0.05 in range; a reading, the larger of its two kinds' log densities
  // (above), floored; plus kLogStatusMismatch when the status differs. Never
  // -infinity, so the weights of a particle set never all vanish.
  constexpr double log_observation(const Observation& z, const State& x_next, int /*a*/) const {
    const double status = z.status == x_next.status ? 0.0 : kLogStatusMismatch;
    return status + log_reading(z, x_next);
  }

  // The reading's part of log O(z | x').
  static constexpr double log_reading(const Observation& z, const State& x_next) {
    const int b = beacon_in_range(x_next.x, x_next.y);
    if (z.beacon < 0) return b < 0 ? 0.0 : kLogMiss;
    if (z.beacon >= static_cast<std::int32_t>(kNumBeacons)) return kLogReadingFloor;
    const auto k = static_cast<std::size_t>(z.beacon);
    const double ex = z.dx - (x_next.x - kBeaconX[k]);
    const double ey = z.dy - (x_next.y - kBeaconY[k]);
    const double e2 = ex * ex + ey * ey;
    double l = kLogOutlierPeak - 0.5 * e2 * kInvOutlierVar;
    if (b == z.beacon) {
      const double precise = kLogReadingPeak - 0.5 * e2 * kInvReadingVar;
      if (precise > l) l = precise;
    }
    return l > kLogReadingFloor ? l : kLogReadingFloor;
  }

  constexpr double reward(const State& x, int /*a*/) const {
    switch (x.status) {
      case kActive: return kStepReward;
      case kReachedGoal: return kGoalReward;
      case kCollided: return kCollisionReward;
      default: return 0.0;
    }
  }

  // The frontier value (sextant/model/knowledge.hpp): h(x) is the return,
  // from the step after x, of always moving east without noise: -1 a step,
  // then +100 if the robot passes the gap into the goal or -100 when it
  // meets the wall, where passing needs |y| < kGapHalfWidth - kRolloutMargin
  // (the drift the rollout leaves out); 0 once an event has been paid.
  // Averaged over a leaf's particles it is about the chance of passing blind
  // from there, which is what makes a localised belief worth more than a
  // spread one at the tree's frontier (a known-position value would make
  // them equal: the QMDP trap). It is an estimate of a fixed policy's value,
  // not a bound.
  double terminal_value(const State& x) const;

  // The closed loop's end: nothing is left to earn (model_run.hpp).
  static constexpr bool terminal(const State& x) { return x.status == kEnded; }
};

static_assert(model::GenerativeModel<PreciseBeaconModel>);

// The east rollout's horizon: far enough for any start the problem can
// reach (0.95^400 < 1e-8), and a bound on the loop for a particle that never
// meets the wall or the goal.
inline constexpr int kMaxRolloutSteps = 400;
// The rollout's margin inside the gap: about 1.4 standard deviations of the
// lateral drift of the two unit moves that cross the wall (0.05 sqrt 2).
inline constexpr double kRolloutMargin = 0.1;

}  // namespace sextant::precise_beacon
