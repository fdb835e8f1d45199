#pragma once
// RockSample(n, k) (Smith & Simmons, "Heuristic Search Value Iteration for
// POMDPs", UAI 2004) against the model interface, with the conventions of the
// online benchmarks (DESPOT's and POMCP's RockSample; docs/rocksample.md cites
// them):
//   - a robot on an n x n grid knows its cell; each of k rocks at known cells
//     is good or bad, independently with probability 1/2 at the start;
//   - actions: 0 north, 1 south, 2 east, 3 west, 4 sample, 5 + i check rock i;
//   - sampling a good rock pays +10 and makes it bad, a bad one -10, sampling
//     where there is no rock -100; a move into the north, south or west wall
//     costs -100 and leaves the robot where it is; moving east off the grid
//     pays +10 and ends the problem (an absorbing state with zero reward);
//   - check i observes rock i: correct with probability (1 + eta) / 2, where
//     eta = 2^(-d / d0) = exp(-d ln 2 / d0), d the Euclidean distance to the
//     rock and d0 = 20 the half-efficiency distance; every other action
//     observes "none";
//   - discount 0.95.
// Transitions are deterministic: the noise is a constant, and the belief is
// over the rocks only.
//
// The frontier hooks (model/knowledge.hpp):
//   - V_known(x), the value with the rocks known (hindsight), exactly: the
//     best tour that samples good rocks in some order and then exits, from a
//     table computed once over subsets of rocks. It is at least V*(x) for
//     every state;
//   - V_east(x), the value of the blind policy "always east": 10 gamma^m, m
//     the moves to the east column. A policy the robot can run, so at most
//     V*(x);
//   - terminal_value(x) = h(x) = (W(x) - r0(x)) / gamma, W = V_known
//     (Frontier::hindsight, the default) or V_east (Frontier::east), chosen
//     at construction, and r0(x) the best reward that does not depend on the
//     rocks (10 in the east column: the exit; else 0). The planners' leaf is
//     max_a r(b_d, a) + gamma E[h(x)], h counted after the last decision
//     (knowledge.hpp): with W itself the exit's +10 would be counted twice
//     in the east column (the exit, then W as if still there) and a robot
//     there would put off the exit forever. With this h the leaf is
//     E[W] + max(0, max_a r(b_d, a) - r0): at least E[V_known] for the
//     hindsight leaf, so admissible; for the east leaf it is always-east's
//     value, except where sampling a likely-good rock is the leaf's best
//     action (then above "sample, then east" by 10 gamma^m (1 - gamma)), so
//     a rollout estimate rather than a strict lower bound;
//   - upper_bound(x, k) = V_known(x) / gamma: the fully observable value
//     satisfies V(x) >= R(x, a) + gamma V(x') for every action, and every
//     action with R < 0 leaves x where it is, so V / gamma >= R + V(x')
//     too; it bounds any k steps followed by either h;
//   - lower_bound(x, k): k steps of "always east", then h, exactly.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "sextant/base/portable_math.hpp"
#include "sextant/base/random.hpp"
#include "sextant/model/generative_model.hpp"
#include "sextant/model/knowledge.hpp"
#include "sextant/rocksample/rocksample_map.hpp"

namespace sextant::rocksample {

inline constexpr int kNorth = 0;
inline constexpr int kSouth = 1;
inline constexpr int kEast = 2;
inline constexpr int kWest = 3;
inline constexpr int kSample = 4;
inline constexpr int kFirstCheck = 5;  // check rock i is action kFirstCheck + i

inline constexpr int kObsNone = 0;
inline constexpr int kObsGood = 1;
inline constexpr int kObsBad = 2;

inline constexpr double kGoodSample = 10.0;
inline constexpr double kBadSample = -10.0;
inline constexpr double kExitReward = 10.0;
inline constexpr double kIllegal = -100.0;  // a move into a wall, or sampling where there is no rock
inline constexpr double kHalfEfficiencyDistance = 20.0;
inline constexpr double kDiscount = 0.95;

// What terminal_value(x) is (see the header comment).
enum class Frontier : std::uint8_t { hindsight, east };

// x == kExited: the robot has left the grid (the absorbing terminal state).
inline constexpr std::uint8_t kExited = 0xFF;

// 4 bytes, no padding (the planners and the conformance kit compare states
// byte for byte). Bit i of `rocks` is 1 when rock i is good.
struct State {
  std::uint8_t x = 0;
  std::uint8_t y = 0;
  std::uint16_t rocks = 0;
};
static_assert(sizeof(State) == 4);

// Particle i of the exact initial belief on `map`: the robot at the start,
// the rocks of configuration i (mod 2^K), so particles 0 .. 2^K - 1 are every
// configuration once.
template <int K>
constexpr State configuration_particle(const RockMap<K>& map, std::uint32_t i) {
  return State{map.start.x, map.start.y, static_cast<std::uint16_t>(i % (1u << K))};
}

template <int K>
class RockSampleModel {
  static_assert(K >= 1 && K <= 16, "rocks are bits of a 16-bit field");

 public:
  using State = rocksample::State;
  using Observation = int;
  // Transitions are deterministic; the planners still draw one noise per
  // particle, so it is a constant.
  using Noise = std::uint8_t;
  static constexpr int kRocks = K;
  static constexpr int kActions = kFirstCheck + K;
  static constexpr int kMaxSize = 16;

  explicit RockSampleModel(const RockMap<K>& map, Frontier frontier = Frontier::hindsight)
      : map_(map), frontier_(frontier) {
    for (auto& row : rock_at_) row.fill(-1);
    for (int i = 0; i < K; ++i) rock_at_[map.rocks[i].x][map.rocks[i].y] = static_cast<std::int8_t>(i);
    double p = 1.0;
    for (int d = 0; d < 2 * kMaxSize + 1; ++d) {
      gamma_pow_[d] = p;
      p *= kDiscount;
    }
    for (int dx = 0; dx < kMaxSize; ++dx) {
      for (int dy = 0; dy < kMaxSize; ++dy) {
        const double d = std::sqrt(static_cast<double>(dx * dx + dy * dy));
        const double eta = portable::exp2_nonpositive(-d / kHalfEfficiencyDistance);
        const double correct = 0.5 * (1.0 + eta);
        correct_[dx][dy] = correct;
        log_correct_[dx][dy] = portable::log_positive(correct);
        log_wrong_[dx][dy] = portable::log_positive(1.0 - correct);
      }
    }
    build_hindsight_table();
  }

  const RockMap<K>& map() const { return map_; }
  int size() const { return map_.size; }
  int num_actions() const { return kActions; }
  double discount() const { return kDiscount; }

  // The start: the robot at the map's start, the rocks given (bit i good).
  State start(std::uint16_t rocks) const { return State{map_.start.x, map_.start.y, rocks}; }
  State configuration(std::uint32_t i) const { return configuration_particle(map_, i); }  // of b0, exact
  bool terminal(const State& x) const { return x.x == kExited; }
  // The rock in the robot's cell, -1 if none (or exited).
  int rock_here(const State& x) const { return terminal(x) ? -1 : rock_at_[x.x][x.y]; }
  static bool good(const State& x, int rock) { return ((x.rocks >> rock) & 1u) != 0; }

  Noise draw_noise(const RandomStream&, std::uint32_t) const { return 0; }

  State apply(const State& x, int a, Noise) const {
    if (terminal(x)) return x;
    State next = x;
    const int n = map_.size;
    switch (a) {
      case kNorth:
        if (x.y + 1 < n) next.y = static_cast<std::uint8_t>(x.y + 1);
        break;
      case kSouth:
        if (x.y >= 1) next.y = static_cast<std::uint8_t>(x.y - 1);
        break;
      case kEast: next.x = x.x + 1 < n ? static_cast<std::uint8_t>(x.x + 1) : kExited; break;
      case kWest:
        if (x.x >= 1) next.x = static_cast<std::uint8_t>(x.x - 1);
        break;
      case kSample: {
        const int r = rock_here(x);
        if (r >= 0) next.rocks = static_cast<std::uint16_t>(x.rocks & ~(1u << r));
        break;
      }
      default: break;  // a check moves nothing
    }
    return next;
  }

  State step(const State& x, int a, const RandomStream& stream, std::uint32_t index) const {
    return apply(x, a, draw_noise(stream, index));
  }

  // A check reports the rock's true state with probability correct(d); the
  // distance is that of x', which is x's cell (a check does not move).
  Observation sample_observation(const State& x_next, int a, const RandomStream& stream, std::uint32_t index) const {
    const int rock = a - kFirstCheck;
    if (rock < 0 || rock >= K || terminal(x_next)) return kObsNone;
    const bool truth = good(x_next, rock);
    const bool right = stream.uniform(index) < correct(x_next, rock);
    return (truth == right) ? kObsGood : kObsBad;
  }

  double log_observation(Observation z, const State& x_next, int a) const {
    const int rock = a - kFirstCheck;
    if (rock < 0 || rock >= K || terminal(x_next)) return z == kObsNone ? 0.0 : kImpossible;
    if (z != kObsGood && z != kObsBad) return kImpossible;
    const int dx = distance(x_next.x, map_.rocks[rock].x), dy = distance(x_next.y, map_.rocks[rock].y);
    return (z == kObsGood) == good(x_next, rock) ? log_correct_[dx][dy] : log_wrong_[dx][dy];
  }

  double reward(const State& x, int a) const {
    if (terminal(x)) return 0.0;
    const int n = map_.size;
    switch (a) {
      case kNorth: return x.y + 1 < n ? 0.0 : kIllegal;
      case kSouth: return x.y >= 1 ? 0.0 : kIllegal;
      case kEast: return x.x + 1 < n ? 0.0 : kExitReward;
      case kWest: return x.x >= 1 ? 0.0 : kIllegal;
      case kSample: {
        const int r = rock_here(x);
        if (r < 0) return kIllegal;
        return good(x, r) ? kGoodSample : kBadSample;
      }
      default: return 0.0;
    }
  }

  bool state_only_reward() const { return false; }
  double max_abs_reward() const { return -kIllegal; }

  // The probability that checking `rock` from x's cell reports its true state.
  double correct(const State& x, int rock) const {
    return correct_[distance(x.x, map_.rocks[rock].x)][distance(x.y, map_.rocks[rock].y)];
  }

  Frontier frontier() const { return frontier_; }

  // V_known(x) and V_east(x) (see the header comment); 0 once exited.
  double known_value(const State& x) const { return terminal(x) ? 0.0 : hindsight(x.x, x.y, x.rocks); }
  double east_value(const State& x) const { return terminal(x) ? 0.0 : gamma_to(map_.size - 1 - x.x) * kExitReward; }

  double terminal_value(const State& x) const {
    if (terminal(x)) return 0.0;
    const double w = frontier_ == Frontier::east ? east_value(x) : known_value(x);
    const double r0 = x.x + 1 == map_.size ? kExitReward : 0.0;
    return (w - r0) / kDiscount;
  }
  // W >= r0 (in the east column W includes the exit's +10), so h >= 0; W is
  // at most 10 gamma^m for always-east outside the east column (10 in it),
  // and at most every rock's +10 and the exit's for V_known.
  model::ValueRange terminal_value_range() const {
    const double most = frontier_ == Frontier::east ? kExitReward : kGoodSample * K + kExitReward;
    return {0.0, most / kDiscount};
  }

  double upper_bound(const State& x, int /*steps_to_go*/) const { return known_value(x) / kDiscount; }

  // "Always east": m = n - 1 - x moves reach the east column, move m + 1
  // exits with +10 at time m. Within k steps that pays gamma^m 10; otherwise
  // the robot stands k cells further east with the rocks unchanged, worth
  // gamma^k h there.
  double lower_bound(const State& x, int steps_to_go) const {
    if (terminal(x)) return 0.0;
    const int m = map_.size - 1 - x.x;
    if (steps_to_go > m) return gamma_to(m) * kExitReward;
    const int k = steps_to_go < 0 ? 0 : steps_to_go;
    const State ahead{static_cast<std::uint8_t>(x.x + k), x.y, x.rocks};
    return gamma_to(k) * terminal_value(ahead);
  }

 private:
  static constexpr double kImpossible = -std::numeric_limits<double>::infinity();
  static constexpr std::uint32_t kSubsets = 1u << K;

  static int distance(int a, int b) { return a > b ? a - b : b - a; }

  // gamma^d from the table; d is at most 2 (n - 1) for the states of the
  // grid, and the clamp keeps a state off the grid from reading past it.
  double gamma_to(int d) const {
    constexpr int kLast = 2 * kMaxSize;
    return gamma_pow_[static_cast<std::size_t>(d < 0 ? 0 : (d > kLast ? kLast : d))];
  }

  // V(cell, S): the best discounted return from `cell` with the good rocks S
  // known: exit (east, n - 1 - x moves then the exit at that time), or go to a
  // good rock i (d_i moves, the sample at time d_i) and continue from its
  // cell with S \ {i}. Moves are free on an empty grid, so the shortest way
  // is the Manhattan distance.
  double hindsight(int x, int y, std::uint32_t good_rocks) const {
    double best = gamma_to(map_.size - 1 - x) * kExitReward;
    for (int i = 0; i < K; ++i) {
      if (((good_rocks >> i) & 1u) == 0) continue;
      const int d = distance(x, map_.rocks[i].x) + distance(y, map_.rocks[i].y);
      const double v =
          gamma_to(d) *
          (kGoodSample + kDiscount * at_rock_[static_cast<std::size_t>(i) * kSubsets + (good_rocks & ~(1u << i))]);
      best = v > best ? v : best;
    }
    return best;
  }

  // at_rock_[i][S] = V(cell of rock i, S): the hindsight recursion reads only
  // subsets smaller than S (S without one of its rocks), so increasing S
  // fills the table in one pass.
  void build_hindsight_table() {
    for (std::uint32_t s = 0; s < kSubsets; ++s) {
      for (int i = 0; i < K; ++i) {
        at_rock_[static_cast<std::size_t>(i) * kSubsets + s] = hindsight(map_.rocks[i].x, map_.rocks[i].y, s);
      }
    }
  }

  RockMap<K> map_;
  Frontier frontier_;
  std::array<std::array<std::int8_t, kMaxSize>, kMaxSize> rock_at_{};
  std::array<double, 2 * kMaxSize + 1> gamma_pow_{};
  std::array<std::array<double, kMaxSize>, kMaxSize> correct_{};
  std::array<std::array<double, kMaxSize>, kMaxSize> log_correct_{};
  std::array<std::array<double, kMaxSize>, kMaxSize> log_wrong_{};
  std::array<double, static_cast<std::size_t>(K) * kSubsets> at_rock_{};
};

using RockSample78 = RockSampleModel<8>;
using RockSample1111 = RockSampleModel<11>;

static_assert(model::HasTerminalValue<RockSample78>);
static_assert(model::HasUpperBound<RockSample78>);
static_assert(model::HasLowerBound<RockSample78>);

}  // namespace sextant::rocksample
