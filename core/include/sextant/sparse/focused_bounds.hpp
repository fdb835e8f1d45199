#pragma once
// The cheap bounds of the focused planner (docs/algorithm.md section 10): an
// interval on the full sparse planner's value of a node it has not expanded,
// valid for the very samples the full planner draws, not only in expectation.
//
// Every particle of a posterior below a propagated node p is one of p's
// propagated particles (reweighting and resampling only choose among them),
// and every weighted mean lies between the least and the greatest of the
// values it averages. So the full planner's value of any child of p is
// bracketed by the extremes over p's propagated particles of the next reward,
// plus per-step bounds on the rewards further down. Those come from the
// optional model hook below, or from max_abs_reward() when a model has none.
#include <cmath>
#include <cstddef>
#include <limits>

#include "sextant/base/panic.hpp"
#include "sextant/model/generative_model.hpp"
#include "sextant/model/knowledge.hpp"

namespace sextant::sparse {

// Optional model hook for the focused planner, in addition to
// model/knowledge.hpp:
//
//   RewardReach reward_reach(const State& x, int steps, int blind_action) const;
//       hi >= R(y, b) for every action b and every state y the model can reach
//       from x in `steps` steps under any actions and any noise draw it can
//       produce; lo <= R(y, b) for every b and every y it can reach from x by
//       `steps` repetitions of `blind_action`. Per step, not summed: the
//       planner takes the extremes over a node's particles step by step,
//       which is what keeps them valid under the tree's reweighting (the
//       maximum over the particles of a summed trajectory bound is not a bound
//       on a reweighted tree's value).
//
//   double reward_reach_greatest_hi(const State* xs, std::size_t n, int steps) const;
//   double reward_reach_least_lo(const State* xs, std::size_t n, int steps, int blind_action) const;
//       Optional, with reward_reach: the greatest hi and the least lo of
//       reward_reach(xs[i], steps, .) over i < n (n > 0), the same values,
//       for a model that can find them faster than state by state.
struct RewardReach {
  double lo = 0.0;
  double hi = 0.0;
};

template <typename M>
concept HasRewardReach = requires(const M& m, const typename M::State& x, int steps, int action) {
  { m.reward_reach(x, steps, action) } -> std::convertible_to<RewardReach>;
};

template <typename M>
concept HasRewardReachExtremes = HasRewardReach<M> &&
    requires(const M& m, const typename M::State* xs, std::size_t n, int steps, int action) {
  { m.reward_reach_greatest_hi(xs, n, steps) } -> std::convertible_to<double>;
  { m.reward_reach_least_lo(xs, n, steps, action) } -> std::convertible_to<double>;
};

// The greatest of value(b) over b < count, where value(b) <= ceiling[b]:
// the b are taken in decreasing order of their ceilings (the first of equal
// ones first), and once no ceiling left exceeds the greatest value so far
// the rest are never computed. The same maximum as computing them all, for
// values that are dear to compute under ceilings that are cheap. A NaN
// ceiling bounds nothing: its value is computed. -infinity when count is 0.
// At most kMaxChoices values.
inline constexpr int kMaxChoices = 64;
template <typename Value>
double greatest_under_ceilings(int count, const double* ceiling, Value&& value) {
  SEXTANT_CHECK(count <= kMaxChoices);
  const auto top = [&](int c) { return std::isnan(ceiling[c]) ? std::numeric_limits<double>::infinity() : ceiling[c]; };
  double best = -std::numeric_limits<double>::infinity();
  bool done[kMaxChoices] = {};
  for (int left = count; left > 0; --left) {
    int b = -1;
    for (int c = 0; c < count; ++c) {
      if (!done[c] && (b < 0 || top(c) > top(b))) b = c;
    }
    if (!(top(b) > best)) break;  // value(b) <= ceiling[b] <= best, and so for every b left
    done[b] = true;
    const double v = value(b);
    best = v > best ? v : best;
  }
  return best;
}

// The largest |z| of any standard normal the ziggurat sampler returns
// (base/ziggurat.hpp, behind RandomStream::normal_pair and the batch draws):
// its tail draws are r + t with t = -log(1 - u) / r and 1 - u >= 2^-53, so
// |z| <= r + 53 ln 2 / r = 13.7078 (r = kTailStart); the other layers stay
// below r. A model whose noise is a bounded multiple of such draws can give
// reward_reach bounds that hold for every draw. tests/core/test_sparse_focused.cpp
// recomputes the bound with the sampler's own log.
inline constexpr double kNormalDrawBound = 13.71;

// Widens a bound computed in floating point past the rounding of the full
// planner's weighted means (a mean of equal values can round one ulp above
// them): far more than the rounding, far less than any gap that matters.
inline double widen_up(double v) { return std::isfinite(v) ? v + 1e-9 * (1.0 + std::fabs(v)) : v; }
inline double widen_down(double v) { return std::isfinite(v) ? v - 1e-9 * (1.0 + std::fabs(v)) : v; }

}  // namespace sextant::sparse
