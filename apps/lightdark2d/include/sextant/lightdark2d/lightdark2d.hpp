#pragma once
// Light-dark in two dimensions (docs/lightdark2d.md): a point robot in a
// bounded area must pass the gap of a wall to reach a goal beyond it, both in
// the dark. It knows how far south of the wall it starts, but hardly where
// along it. Its position readings are sharp only in a vertical band of light
// east of the start. A robot that walks straight north from its belief's
// mean meets the wall with its start uncertainty (2 m, one standard
// deviation, across a gap 3 m wide) and hits it nearly half the time; one
// that walks about 6 m east into the light first, reads there and walks back
// by the reading passes the gap nearly always.
//
// Layout (metres, x east, y north):
//   - the area: -5 <= x <= 15, -1 <= y <= 11; leaving it is a collision;
//   - the wall: 5 <= y <= 6 across the whole area except the gap
//     0.5 < x < 3.5, as two rectangles;
//   - the goal: the box 0.5 <= x <= 3.5, 7 <= y <= 10, north of the gap;
//   - the start: (2, 1.5) + N(0, diag(2^2, 0.1^2)), clamped into
//     -4.5 <= x <= 9.5, -0.5 <= y <= 4 (free space south of the wall);
//   - the light: the band 8 <= x <= 13, where a reading's noise is 0.15 m;
//     outside it the noise grows with the square of the distance d from the
//     band, 0.15 + d^2 m (1.15 m at x = 7, 4.15 m at x = 6), up to 10 m, the
//     noise everywhere west of x = 4.86: at the start, at the gap and on
//     both sides of it. The flat dark matters: a noise whose scale changes
//     with x tells where the robot is by how far its readings scatter, and
//     the straight route would then localise itself.
//
// Moves: unit steps east, north, west and south, each with additive motion
// noise N(0, 0.03^2) per axis. Every step reads the position reached, both
// coordinates plus N(0, sigma(x)^2) each, and the status of the state reached
// (the robot knows whether it has reached the goal or hit something: its
// bump switch and the goal's marker), as precise beacon does.
//
// Terminal events, as in precise beacon: the model interface has no terminal
// flag, so the state carries a status. A move whose straight segment touches
// an obstacle, or that ends outside the area, sets the collided status; one
// that ends in the goal box without that, the reached status. Those states
// pay -100 and +100; their successor under every action is the absorbing end
// state, worth 0. Every other state pays -1 (the step cost). The reward
// depends on the state only. Discount 0.95.
//
// Determinism: the geometry and the motion use only +, -, *, / and
// comparisons on doubles; the likelihood takes one std::log of sigma.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "sextant/base/random.hpp"
#include "sextant/model/generative_model.hpp"
#include "sextant/sparse/draws.hpp"

namespace sextant::lightdark2d {

// Actions: unit moves.
inline constexpr int kEast = 0, kNorth = 1, kWest = 2, kSouth = 3;
inline constexpr int kNumActions = 4;

// Motion noise per axis of one unit move.
inline constexpr double kMotionStd = 0.03;

// An axis-aligned rectangle, closed.
struct Box {
  double x_min, x_max, y_min, y_max;
};

inline constexpr Box kArea = {-5.0, 15.0, -1.0, 11.0};
inline constexpr double kWallSouth = 5.0;
inline constexpr double kWallNorth = 6.0;
inline constexpr double kGapWest = 0.5;
inline constexpr double kGapEast = 3.5;
inline constexpr std::size_t kNumObstacles = 2;
inline constexpr Box kObstacles[kNumObstacles] = {{kArea.x_min, kGapWest, kWallSouth, kWallNorth},
                                                  {kGapEast, kArea.x_max, kWallSouth, kWallNorth}};
inline constexpr Box kGoal = {kGapWest, kGapEast, 7.0, 10.0};
// The gap's (and the goal's) axis and half-width.
inline constexpr double kGapAxis = 0.5 * (kGapWest + kGapEast);
inline constexpr double kGapHalfWidth = 0.5 * (kGapEast - kGapWest);

inline constexpr double kStartX = 2.0;
inline constexpr double kStartY = 1.5;
inline constexpr double kStartStdX = 2.0;
inline constexpr double kStartStdY = 0.1;
inline constexpr Box kStartRegion = {-4.5, 9.5, -0.5, 4.0};

// The light: sigma(x) = min(kDarkStd, kLitStd + kDarkGain * d^2), with
// d = max(0, |x - kLightAxis| - kLightHalfWidth): the smaller of a convex
// function of x and a constant, so its largest value over an interval is
// at one of the interval's ends (the policies' bounds use that).
inline constexpr double kLightAxis = 10.5;
inline constexpr double kLightHalfWidth = 2.5;
inline constexpr double kLitStd = 0.15;
inline constexpr double kDarkGain = 1.0;
inline constexpr double kDarkStd = 10.0;

inline constexpr double kGoalReward = 100.0;
inline constexpr double kCollisionReward = -100.0;
inline constexpr double kStepReward = -1.0;
inline constexpr double kDiscount = 0.95;

// log(2 pi), the normalising constant of a 2-D Gaussian with one sigma.
inline constexpr double kLog2Pi = 1.8378770664093453;
// Added to the log-likelihood when the observed status is not the state's:
// far below any reading's, and finite (a false bump of tiny probability), so
// that a particle set in which every particle disagrees keeps its weights.
inline constexpr double kLogStatusMismatch = -60.0;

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

// A reading of the position reached and that state's status.
struct Observation {
  double x = 0.0;
  double y = 0.0;
  std::int32_t status = kActive;
  std::int32_t reserved = 0;
};

// The reading's noise scale at abscissa x.
constexpr double light_sigma(double x) {
  const double off = (x < kLightAxis ? kLightAxis - x : x - kLightAxis) - kLightHalfWidth;
  if (!(off > 0.0)) return kLitStd;
  const double s = kLitStd + kDarkGain * off * off;
  return s < kDarkStd ? s : kDarkStd;
}

constexpr bool in_box(double x, double y, const Box& b) {
  return x >= b.x_min && x <= b.x_max && y >= b.y_min && y <= b.y_max;
}

// Whether the segment from (x0, y0) to (x1, y1) touches the closed box b:
// the segment clipped to each axis's slab (Liang-Barsky) is not empty.
constexpr bool segment_meets_box(double x0, double y0, double x1, double y1, const Box& b) {
  double lo = 0.0, hi = 1.0;
  const auto clip = [&](double p, double d, double p_min, double p_max) {
    if (d < 1e-12 && d > -1e-12) return p >= p_min && p <= p_max;
    double t0 = (p_min - p) / d, t1 = (p_max - p) / d;
    if (t0 > t1) {
      const double t = t0;
      t0 = t1;
      t1 = t;
    }
    if (t0 > lo) lo = t0;
    if (t1 < hi) hi = t1;
    return lo <= hi;
  };
  return clip(x0, x1 - x0, b.x_min, b.x_max) && clip(y0, y1 - y0, b.y_min, b.y_max);
}

// A move from (x0, y0) to (x1, y1) collides when its segment touches an
// obstacle or it ends outside the area (the area is convex, so a segment
// that starts inside leaves it only if its end is outside).
constexpr bool move_collides(double x0, double y0, double x1, double y1) {
  if (!in_box(x1, y1, kArea)) return true;
  for (const Box& b : kObstacles) {
    if (segment_meets_box(x0, y0, x1, y1, b)) return true;
  }
  return false;
}

// Whether the closed box r touches an obstacle or leaves the area: the
// policies' test that every path inside r is free (frontier_policies.hpp).
constexpr bool box_blocked(const Box& r) {
  if (r.x_min < kArea.x_min || r.x_max > kArea.x_max || r.y_min < kArea.y_min || r.y_max > kArea.y_max) return true;
  for (const Box& b : kObstacles) {
    if (r.x_min <= b.x_max && r.x_max >= b.x_min && r.y_min <= b.y_max && r.y_max >= b.y_min) return true;
  }
  return false;
}

constexpr double move_x(int a) { return a == kEast ? 1.0 : (a == kWest ? -1.0 : 0.0); }
constexpr double move_y(int a) { return a == kNorth ? 1.0 : (a == kSouth ? -1.0 : 0.0); }

class LightDark2D {
 public:
  using State = lightdark2d::State;
  using Observation = lightdark2d::Observation;
  using Noise = sparse::NormalPair;  // the motion noise, in standard units

  constexpr int num_actions() const { return kNumActions; }
  constexpr double discount() const { return kDiscount; }
  constexpr bool state_only_reward() const { return true; }
  constexpr double max_abs_reward() const { return kGoalReward; }

  Noise draw_noise(const RandomStream& stream, std::uint32_t index) const { return sparse::normal_pair(stream, index); }

  // Active: move by a plus the noise, then the collision and the goal tests.
  // An event state moves on to the end state; the end state stays.
  constexpr State apply(const State& x, int a, const Noise& n) const {
    State next = x;
    if (x.status != kActive) {
      next.status = kEnded;
      return next;
    }
    next.x = x.x + move_x(a) + kMotionStd * n.first;
    next.y = x.y + move_y(a) + kMotionStd * n.second;
    if (move_collides(x.x, x.y, next.x, next.y)) {
      next.status = kCollided;
    } else if (in_box(next.x, next.y, kGoal)) {
      next.status = kReachedGoal;
    }
    return next;
  }

  State step(const State& x, int a, const RandomStream& stream, std::uint32_t index) const {
    return apply(x, a, draw_noise(stream, index));
  }

  // The position reached plus N(0, sigma(x')^2 I), and its status.
  constexpr Observation sample_observation(const State& x_next, int /*a*/, const RandomStream& stream,
                                           std::uint32_t index) const {
    const auto n = stream.normal_pair(index);
    const double s = light_sigma(x_next.x);
    Observation z;
    z.x = x_next.x + s * n[0];
    z.y = x_next.y + s * n[1];
    z.status = x_next.status;
    return z;
  }

  // log O(z | x'): the 2-D Gaussian's log density, plus kLogStatusMismatch
  // when the status differs; -infinity for a reading that is not finite.
  double log_observation(const Observation& z, const State& x_next, int a) const {
    return log_observation_with(z, likelihood_terms(x_next, a));
  }
  // log_observation split in two (model/batch.hpp): sigma(x') and its log
  // depend on x' alone, so the planners compute them once per propagated
  // particle, not once per particle and reading.
  struct LikelihoodTerms {
    double x = 0.0;
    double y = 0.0;
    double sigma = 1.0;
    double two_log_sigma = 0.0;
    std::int32_t status = kActive;
    std::int32_t reserved = 0;
  };
  LikelihoodTerms likelihood_terms(const State& x_next, int /*a*/) const {
    const double s = light_sigma(x_next.x);
    return {x_next.x, x_next.y, s, 2.0 * std::log(s), x_next.status, 0};
  }
  double log_observation_with(const Observation& z, const LikelihoodTerms& t) const {
    if (!std::isfinite(z.x) || !std::isfinite(z.y)) return -std::numeric_limits<double>::infinity();
    const double u = (z.x - t.x) / t.sigma, v = (z.y - t.y) / t.sigma;
    const double status = z.status == t.status ? 0.0 : kLogStatusMismatch;
    return status - 0.5 * (u * u + v * v) - t.two_log_sigma - kLog2Pi;
  }

  constexpr double reward(const State& x, int /*a*/) const {
    switch (x.status) {
      case kActive: return kStepReward;
      case kReachedGoal: return kGoalReward;
      case kCollided: return kCollisionReward;
      default: return 0.0;
    }
  }

  // The closed loop's end: nothing is left to earn (model_run.hpp).
  static constexpr bool terminal(const State& x) { return x.status == kEnded; }
};

// Draw i of the start belief: the true start of an episode and each of the
// robot's particles.
struct StartDraw {
  State operator()(const RandomStream& stream, std::uint32_t i) const {
    const auto n = stream.normal_pair(i);
    const auto clamp = [](double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); };
    State x;
    x.x = clamp(kStartX + kStartStdX * n[0], kStartRegion.x_min, kStartRegion.x_max);
    x.y = clamp(kStartY + kStartStdY * n[1], kStartRegion.y_min, kStartRegion.y_max);
    return x;
  }
};

// The unit moves that a robot which knows its position exactly needs, without
// noise, to reach the goal from (x, y): sideways until x is strictly inside
// the gap's span, then north or south into the goal's rows (at least one
// move). Sideways first is also the shortest route from south of the wall,
// which must cross it inside the gap.
constexpr int known_position_moves(double x, double y) {
  const double off = (x < kGapAxis ? kGapAxis - x : x - kGapAxis) - kGapHalfWidth;
  int moves = 0;
  for (double r = off; r >= 0.0 && moves < 64; r -= 1.0) ++moves;
  int rows = 0;
  for (double t = y; t < kGoal.y_min && rows < 64; t += 1.0) ++rows;
  for (double t = y; t > kGoal.y_max && rows < 64; t -= 1.0) ++rows;
  const int total = moves + rows;
  return total < 1 ? 1 : total;
}

// LightDark2D with a terminal value (sextant/model/knowledge.hpp): h(x) is the
// return, from the step after x, of the known-position route of
// known_position_moves without noise: -1 a step, then +100 on arriving, so
// 100 gamma^(T-1) - (1 - gamma^(T-1)) / (1 - gamma) for a route of T moves;
// 0 once an event has been paid. It is the value a robot that knew where it
// was would expect, the QMDP-like frontier value that ignores what the robot
// does not know (the suite's rows "+h"); it counts no collision and no noise,
// so it is an estimate, not a bound.
class LightDark2DWithTerminalValue : public LightDark2D {
 public:
  double terminal_value(const State& x) const {
    if (x.status != kActive) return 0.0;
    double g = 1.0;
    for (int t = 1; t < known_position_moves(x.x, x.y); ++t) g *= kDiscount;
    return kGoalReward * g - (1.0 - g) / (1.0 - kDiscount);
  }
};

}  // namespace sextant::lightdark2d
