#pragma once
// Beacon navigation (docs/algorithm.md section 8; the paper's Experiment 3): a
// robot in the plane moves by unit actions with Gaussian noise, is rewarded
// for being near the goal and penalised inside obstacles, and observes its
// position relative to the nearest beacon with noise whose variance follows a
// chosen law. Satisfies model::GenerativeModel with State = Observation = Point2.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "sextant/base/fixed_vector.hpp"
#include "sextant/base/random.hpp"
#include "sextant/base/status.hpp"
#include "sextant/sparse/draws.hpp"
#include "sextant/sparse/focused_bounds.hpp"

namespace sextant::beacon {

inline constexpr std::size_t kMaxBeacons = 8;
inline constexpr std::size_t kMaxObstacles = 16;
inline constexpr std::size_t kMaxActions = 4;  // the planners' default and MCU profiles hold 4

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

struct Obstacle {
  Point2 center;
  double radius = 1.0;
  double penalty = 50.0;  // subtracted from the reward inside the disc
};

enum class NoiseLaw : std::uint8_t {
  grows_with_distance,  // the default: Sigma = base_var * max(1, d) * I
  paper_literal,        // the paper's formula: base_var / d * I for d > 1, base_var * I otherwise
  constant,             // base_var * I
};

const char* to_string(NoiseLaw law);

struct BeaconParams {
  FixedVector<Point2, kMaxBeacons> beacons;
  FixedVector<Obstacle, kMaxObstacles> obstacles;
  Point2 goal{};
  double reward_scale = 50.0;  // reward scale / (||x - goal|| + epsilon)
  double goal_epsilon = 0.001;
  double motion_noise_var = 0.01;  // per axis
  NoiseLaw noise_law = NoiseLaw::grows_with_distance;
  double noise_base_var = 0.01;
  FixedVector<Point2, kMaxActions> actions;
  double discount = 1.0;
};

// Checks counts, finiteness and ranges; invalid_argument on the first violation.
Status validate(const BeaconParams& params);

class BeaconModel {
 public:
  using State = Point2;
  using Observation = Point2;
  using Noise = sparse::NormalPair;  // the motion noise, in standard units

  // `params` must outlive the model and pass validate().
  explicit BeaconModel(const BeaconParams& params);

  int num_actions() const { return static_cast<int>(params_->actions.size()); }
  double discount() const { return params_->discount; }
  bool state_only_reward() const { return true; }
  double max_abs_reward() const { return max_abs_reward_; }
  const BeaconParams& params() const { return *params_; }

  // x' = x + a + sqrt(motion_noise_var) * (n1, n2), one Philox block.
  Noise draw_noise(const RandomStream& stream, std::uint32_t index) const { return sparse::normal_pair(stream, index); }
  // draw_noise(stream, i) for i < n, in one batch (sparse/draws.hpp).
  void draw_noises(const RandomStream& stream, std::size_t n, Noise* out) const {
    sparse::normal_pairs(stream, n, out);
  }
  State apply(const State& x, int a, const Noise& n) const {
    const Point2& move = params_->actions[static_cast<std::size_t>(a)];
    return {x.x + move.x + motion_sigma_ * n.first, x.y + move.y + motion_sigma_ * n.second};
  }
  State step(const State& x, int a, const RandomStream& stream, std::uint32_t index) const {
    return apply(x, a, draw_noise(stream, index));
  }
  // z = x' - x_b + sqrt(var(d)) * (n1, n2) for the nearest beacon b.
  Observation sample_observation(const State& x, int a, const RandomStream& stream, std::uint32_t index) const;
  double log_observation(const Observation& z, const State& x, int a) const;
  // log_observation split in two (model/batch.hpp): the nearest beacon, the
  // variance and its log depend on x' alone, so the planners compute them
  // once per propagated particle and weigh each of a node's C observations
  // with the rest, a few operations.
  struct LikelihoodTerms {
    Point2 offset;        // x' - x_b, the reading's mean
    double two_var = 1;   // 2 var(d)
    double log_norm = 0;  // log(2 pi var(d))
  };
  LikelihoodTerms likelihood_terms(const State& x, int a) const;
  double log_observation_with(const Observation& z, const LikelihoodTerms& t) const {
    const double ex = z.x - t.offset.x, ey = z.y - t.offset.y;
    return -(ex * ex + ey * ey) / t.two_var - t.log_norm;
  }
  // scale / (||x - goal|| + epsilon) minus the penalty of every obstacle containing x.
  double reward(const State& x, int) const {
    double r = 0.0;
    rewards(&x, 1, &r);
    return r;
  }
  // reward(xs[i], .) for n states in one pass per term (the deepest level of
  // the tree evaluates |A|^d C^d rewards; loops over arrays keep it cheap).
  // Same operations in the same order as one state at a time: equal values.
  void rewards(const State* xs, std::size_t n, double* out) const;
  // out[i] = reward(apply(x, a, noise[i])) for i < n: the successors of one
  // state, the deepest level's bulk under a simplified node. Same values as
  // applying and rewarding one at a time; one vectorised pass instead.
  void successor_rewards(const State& x, int a, const Noise* noise, std::size_t n, double* out) const;

  // The focused planner's hook (sparse/focused_bounds.hpp): the range of the
  // reward over the states reachable from x in `steps` steps, for every noise
  // draw (each axis moves at most sqrt(motion_noise_var) * kNormalDrawBound
  // per step): hi under any actions (a disc around x), lo when `blind_action`
  // is repeated (a box around x + steps * a). Loose by design: it only has to
  // hold for every draw.
  sparse::RewardReach reward_reach(const State& x, int steps, int blind_action) const;
  // The greatest hi and the least lo of reward_reach over n states, the same
  // values at less cost (the focused planner asks for these extremes over a
  // node's particles for every action and step).
  double reward_reach_greatest_hi(const State* xs, std::size_t n, int steps) const;
  double reward_reach_least_lo(const State* xs, std::size_t n, int steps, int blind_action) const;

  // The nearest beacon's index (0 when there are none) and its distance.
  int nearest_beacon(const State& x, double& distance) const;
  double observation_variance(double distance) const;
  bool in_obstacle(const State& x) const;

 private:
  double reach_hi(double goal_distance, int steps) const;
  double reach_lo(const State& x, int steps, int blind_action) const;
  double goal_term(double distance) const;
  double minus_penalties(double v, double cx, double cy, double spread, const std::uint8_t* which = nullptr,
                         std::size_t count = 0) const;

  const BeaconParams* params_;
  double motion_sigma_;
  double max_abs_reward_;
  double longest_move_ = 0.0;  // the longest action's length
  double reach_bonus_ = 0.0;   // the sum of the negative penalties (bonuses), as a positive number
};

}  // namespace sextant::beacon
