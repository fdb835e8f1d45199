#pragma once
// LightDark1D with frontier policies (sextant/model/knowledge.hpp): at the
// tree's deepest level the robot may hand over to one of 16 fixed policies,
// and the leaf is worth the best of them under the leaf's belief. Two kinds:
//
//   - "read": walk k steps (right for k = 1..6, left for k = 1..2), make the
//     reading there, walk back home as far as the rounded reading says
//     (n = round(o) steps toward 0) and declare. It uses an observation it
//     makes itself, not the tree's belief, so its value from a belief is the
//     belief's mean of its value from each state: a function of the state
//     that a state-by-state terminal value cannot give the tree, because its
//     maximum over k is taken under the belief. It is what makes a detour
//     into the light worth something beyond the tree.
//   - "blind": walk j steps (j = -6..-1 and +1, +2), then declare: worth
//     gamma^|j| (+10 or -10) exactly. With a sharp belief, the walk home.
//
// L_k(x) is a lower bound on the read policy's expected return, computed in
// closed form. From x the robot reaches y = x + s k after k free steps and
// reads o ~ N(y, sigma(y)^2); it declares after |n| more steps at y - n,
// correctly when |y - n| < 1. The n that do are floor(y) and floor(y) + 1
// (only y itself when y is an integer), with the probabilities of o's
// rounding intervals, so the correct outcomes contribute exactly
// sum_n P(n) gamma^(k + |n|) 10; every other n is counted as -10 gamma^k,
// at most what it costs (gamma^|n| <= 1). The end state is worth 0.
//
// The normal CDF comes from std::erfc: these policies run in host planners
// (the suite, docs/lightdark.md), not in a firmware image, whose values must
// be the same bits on every target.
#include <cmath>

#include "sextant/lightdark/lightdark1d.hpp"

namespace sextant::lightdark {

inline constexpr int kReadRightPolicies = 6;  // k = 1..6 steps right
inline constexpr int kReadLeftPolicies = 2;   // k = 1..2 steps left
inline constexpr int kReadPolicies = kReadRightPolicies + kReadLeftPolicies;
inline constexpr int kBlindSteps[] = {-6, -5, -4, -3, -2, -1, 1, 2};
inline constexpr int kBlindPolicies = static_cast<int>(sizeof(kBlindSteps) / sizeof(kBlindSteps[0]));

class LightDark1DWithFrontierPolicies : public LightDark1D {
 public:
  using LightDark1D::LightDark1D;

  static constexpr int frontier_policy_count() { return kReadPolicies + kBlindPolicies; }

  // Policy q: read policies first (right 1..6, left 1..2), then the blind walks.
  double frontier_policy_value(const State& x, int q) const {
    if (x.done != 0) return 0.0;
    if (q < kReadPolicies) {
      const int steps = q < kReadRightPolicies ? q + 1 : q - kReadRightPolicies + 1;
      const double direction = q < kReadRightPolicies ? 1.0 : -1.0;
      return read_policy_value(x.y + direction * static_cast<double>(steps) * kStepSize, steps);
    }
    const int j = kBlindSteps[q - kReadPolicies];
    const double y = x.y + static_cast<double>(j) * kStepSize;
    const double d = y < 0.0 ? -y : y;
    return power(j < 0 ? -j : j) * (d < kGoalRadius ? kCorrectReward : kIncorrectReward);
  }

  // What reading at y after `steps` steps leads to: the probability that
  // the declaration is correct, and the expected discounted reward of the
  // correct declarations, sum over the correct n of P(n) gamma^(steps + |n|) 10.
  struct ReadOutcome {
    double correct = 0.0;
    double correct_value = 0.0;
  };
  ReadOutcome read_outcome(double y, int steps) const {
    ReadOutcome r;
    if (!std::isfinite(y)) return r;
    const double s = light_sigma(y);
    const double f = std::floor(y);
    // P(round(o) = n) = P(n - 0.5 <= o < n + 0.5), for n = f and n = f + 1.
    const auto below = [&](double t) { return 0.5 * std::erfc(-(t - y) / (s * kSqrt2)); };
    const double at_f_low = below(f - 0.5);
    const double at_f_high = below(f + 0.5);
    const double p_f = at_f_high - at_f_low;
    r.correct = p_f;
    r.correct_value = p_f * power(steps_for(f));
    if (y > f) {  // y is not an integer: f + 1 is within 1 of it too
      const double p_next = below(f + 1.5) - at_f_high;
      r.correct += p_next;
      r.correct_value += p_next * power(steps_for(f + 1.0));
    }
    r.correct_value *= power(steps) * kCorrectReward;
    return r;
  }

  // The lower bound of the header for the read policy that reads at y after
  // `steps` steps: every wrong declaration counted at -10 gamma^steps.
  double read_policy_value(double y, int steps) const {
    const ReadOutcome r = read_outcome(y, steps);
    return r.correct_value + (1.0 - r.correct) * power(steps) * kIncorrectReward;
  }

 private:
  static constexpr double kSqrt2 = 1.4142135623730951;

  // |n| as a step count, capped where gamma^|n| is 0 to any precision.
  static int steps_for(double n) {
    const double d = n < 0.0 ? -n : n;
    return d < static_cast<double>(kMaxStepsHome) ? static_cast<int>(d) : kMaxStepsHome;
  }
  double power(int k) const {
    double v = 1.0;
    for (int i = 0; i < k; ++i) v *= discount();
    return v;
  }
};

}  // namespace sextant::lightdark
