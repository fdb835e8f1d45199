#pragma once
// LightDark1D as POMDPModels.jl defines it (src/LightDark.jl, the default
// constructor LightDark1D(0.9, 10.0, -10.0, 1.0, 0.0, default_sigma)),
// against the model interface (sextant/model/generative_model.hpp).
//
// The robot sits at an unknown position y on a line, y0 ~ N(2, 3^2). It may
// step left (y - 1), step right (y + 1) or declare that it is home. Declaring
// with |y| < 1 pays +10, anywhere else -10, and ends the problem; steps are
// free (movement_cost 0). Every step reads y' + N(0, sigma(y')^2) with
// sigma(y) = |y - 5| / sqrt(2) + 0.01: the reading is sharp near y = 5 (the
// light) and poor at the goal, so the robot must walk into the light to
// localise before it can walk home and declare. Transitions are
// deterministic. Discount 0.9.
//
// Termination: the model interface has no terminal flag, so the end of the
// problem is an absorbing state (`done`) whose reward is 0 under every action
// and which every action keeps, as POMDPModels' LightDark1DState with a
// negative status. A planner sees an ordinary state worth nothing from then
// on; a closed loop may stop an episode there (LightDark1D::done).
#include <cmath>
#include <cstdint>
#include <limits>

#include "sextant/base/random.hpp"
#include "sextant/model/generative_model.hpp"
#include "sextant/model/knowledge.hpp"

namespace sextant::lightdark {

// Action indices: index - 1 is POMDPModels' action (-1, 0, +1).
inline constexpr int kLeft = 0;
inline constexpr int kDeclare = 1;
inline constexpr int kRight = 2;

inline constexpr double kCorrectReward = 10.0;
inline constexpr double kIncorrectReward = -10.0;
inline constexpr double kStepSize = 1.0;
inline constexpr double kLightAt = 5.0;
inline constexpr double kGoalRadius = 1.0;  // declaring with |y| < 1 is correct
inline constexpr double kStartMean = 2.0;
inline constexpr double kStartStd = 3.0;

// 1 / sqrt(2), the double nearest to it; sigma(y) is then the same basic
// IEEE operations on every target.
inline constexpr double kInvSqrt2 = 0.7071067811865476;
// log(sqrt(2 pi)), for the Gaussian's normalising constant.
inline constexpr double kLogSqrt2Pi = 0.9189385332046728;

// The position and whether the problem has ended. Two doubles-worth of plain
// bytes with no padding (the conformance kit compares states byte for byte).
struct LightDarkState {
  double y = 0.0;
  std::int32_t done = 0;  // 1: declared; the absorbing end state
  std::int32_t reserved = 0;
};

// The reading's noise scale at y.
constexpr double light_sigma(double y) { return (y < kLightAt ? kLightAt - y : y - kLightAt) * kInvSqrt2 + 0.01; }

class LightDark1D {
 public:
  using State = LightDarkState;
  using Observation = double;
  // Transitions are deterministic; the noise is an empty draw kept because
  // the interface separates a transition into noise and apply.
  using Noise = std::int32_t;

  explicit constexpr LightDark1D(double discount = 0.9) : discount_(discount) {}

  constexpr int num_actions() const { return 3; }
  constexpr double discount() const { return discount_; }

  constexpr Noise draw_noise(const RandomStream& /*stream*/, std::uint32_t /*index*/) const { return 0; }

  constexpr State apply(const State& x, int a, Noise /*noise*/) const {
    State next = x;
    if (x.done != 0) return next;  // absorbing
    if (a == kDeclare) {
      next.done = 1;  // POMDPModels keeps y on declaring
    } else {
      next.y = x.y + static_cast<double>(a - 1) * kStepSize;
    }
    return next;
  }

  constexpr State step(const State& x, int a, const RandomStream& stream, std::uint32_t index) const {
    return apply(x, a, draw_noise(stream, index));
  }

  // y' + N(0, sigma(y')^2), in the end state too (POMDPModels' observation
  // does not look at the status).
  constexpr Observation sample_observation(const State& x_next, int /*a*/, const RandomStream& stream,
                                           std::uint32_t index) const {
    return x_next.y + light_sigma(x_next.y) * stream.normal(index);
  }

  double log_observation(Observation z, const State& x_next, int a) const {
    return log_observation_with(z, likelihood_terms(x_next, a));
  }
  // log_observation split in two (model/batch.hpp): sigma(y') and its log
  // depend on x' alone, so the planners compute them once per propagated
  // particle, not once per particle and reading.
  struct LikelihoodTerms {
    double y = 0.0;
    double sigma = 1.0;
    double log_sigma = 0.0;
  };
  LikelihoodTerms likelihood_terms(const State& x_next, int /*a*/) const {
    const double s = light_sigma(x_next.y);
    return {x_next.y, s, std::log(s)};
  }
  double log_observation_with(Observation z, const LikelihoodTerms& t) const {
    if (!std::isfinite(z)) return -std::numeric_limits<double>::infinity();
    const double u = (z - t.y) / t.sigma;
    return -0.5 * u * u - t.log_sigma - kLogSqrt2Pi;
  }

  constexpr double reward(const State& x, int a) const {
    if (x.done != 0 || a != kDeclare) return 0.0;
    const double d = x.y < 0.0 ? -x.y : x.y;
    return d < kGoalRadius ? kCorrectReward : kIncorrectReward;
  }

  constexpr bool state_only_reward() const { return false; }
  constexpr double max_abs_reward() const { return kCorrectReward; }

  // The closed loop's episode end: the robot has declared.
  static constexpr bool done(const State& x) { return x.done != 0; }
  // A declaration that paid +10: where x is the state the declaration was made in.
  static constexpr bool declared_home(const State& x) {
    const double d = x.y < 0.0 ? -x.y : x.y;
    return d < kGoalRadius;
  }

 private:
  double discount_;
};

// The number of unit steps that bring y within the goal, |y| < 1: what the
// fully observed problem needs before it declares.
// Capped at kMaxStepsHome, where 0.9^k is below 1e-18 and the value is 0 to
// any precision that matters, so a far-out particle costs a bounded loop.
inline constexpr int kMaxStepsHome = 400;
constexpr int steps_home(double y) {
  const double d = y < 0.0 ? -y : y;
  if (!(d < static_cast<double>(kMaxStepsHome))) return kMaxStepsHome;  // also NaN
  int k = 0;
  for (double r = d; r >= kGoalRadius; r -= kStepSize) ++k;
  return k;
}

// LightDark1D with a terminal value at the tree's frontier
// (sextant/model/knowledge.hpp): h(x) = 10 gamma^k(x), with k(x) the steps
// home, the value of the problem when y is known (the MDP's value), and 0 in
// the end state. It is an admissible bound (h >= V*), so the adaptive
// planner's upper bounds stay upper bounds on the infinite-horizon optimum;
// it is also the QMDP-like value that ignores what the robot does not know,
// which is why it alone does not send the robot into the light
// (docs/lightdark.md).
class LightDark1DWithTerminalValue : public LightDark1D {
 public:
  using LightDark1D::LightDark1D;
  double terminal_value(const State& x) const {
    if (x.done != 0) return 0.0;
    double v = kCorrectReward;
    for (int k = steps_home(x.y); k > 0; --k) v *= discount();
    return v;
  }
  // 10 gamma^k lies in (0, 10]; the end state's 0 joins it.
  static constexpr model::ValueRange terminal_value_range() { return {0.0, kCorrectReward}; }
};

}  // namespace sextant::lightdark
