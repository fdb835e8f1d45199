#pragma once
// Optional problem knowledge a model may give the planners for the tree's
// frontier, where the tree stops but the problem does not.
//
//   double terminal_value(const State& x) const;
//       h(x): the value of the problem beyond the horizon, from the state x
//       of a posterior at the tree's deepest level d, after its last
//       decision. The leaf value becomes
//           V(b_d) = max_a r(b_d, a) + gamma * E_{x ~ b_d}[h(x)]
//       instead of max_a r(b_d, a). h does not depend on an action, so the
//       max/min rules of the bounds (docs/algorithm.md section 3) treat it
//       like a state-only reward one level further down.
//
// What it does to the guarantees. The bounds and the certificate are exact
// statements about the depth-d tree whose value continues with h:
//   - certified lb <= Q <= ub holds for that tree, for any h;
//   - if h(x) is the value of some fixed policy from x (a rollout of a
//     default policy), the lower bound is the value of a policy that can be
//     run (the tree's then the default policy's) and so stays a lower bound
//     on the infinite-horizon optimum;
//   - if h(x) >= V*(x) for every x (an admissible bound, e.g. the MDP value),
//     the upper bound stays an upper bound on the infinite-horizon optimum;
//   - an h that is neither only changes which truncated problem is solved:
//     no statement about the infinite horizon follows.
// Without the hook the planners solve the finite-horizon problem of depth d,
// as the paper does.
//
//   model::ValueRange terminal_value_range() const;
//       Optional, with terminal_value: lo <= h(x) <= hi for every state x the
//       model can produce. The focused planner bounds a subtree it has not
//       expanded with it (docs/algorithm.md section 10); without it a
//       terminal value beyond such a subtree leaves its bounds infinite.
//
//   double upper_bound(const State& x, int steps_to_go) const;
//   double lower_bound(const State& x, int steps_to_go) const;
//       U(x, k) and L(x, k): bounds on the discounted reward of the next k
//       steps from state x (k = 0 gives the terminal value's contribution, or
//       0 without one), used by a planner at a node of the tree it has not
//       expanded. Each holds trajectory by trajectory:
//         - U(x, k) >= sum_{t<k} gamma^t R(x_t, a_t) (+ gamma^k h(x_k)) for
//           every action sequence and every noise draw (a hindsight bound:
//           e.g. the best return with the noise known, or k * max R);
//         - L(x, k) <= the same sum for one fixed blind policy (an action
//           sequence the robot can run without knowing x, e.g. "always
//           action 0") under every noise draw.
//       What they bound. Averaged over a belief, they bound the POMDP's own
//       values: V*(b) <= E_{x~b}[U(x, k)] (no policy does better than one
//       that knows the noise), and E_{x~b}[L(x, k)] <= the blind policy's
//       value, which is at most V*(b). A planner may use their particle means
//       to choose where to look and as such bounds of the POMDP, labelled as
//       holding in expectation (the means are estimates). They are not
//       bounds on a sampled tree's values, not even as a maximum or minimum
//       over a node's particles: the tree reweights its particles at every
//       level, so its value mixes the steps of different particles. A
//       certificate on the sampled tree needs per-step bounds (the focused
//       planner's reward_reach hook, sparse/focused_bounds.hpp).
//       Consistency, which keeps the bounds monotone as a tree deepens:
//       U(x, k) >= R(x, a) + gamma * U(step(x, a, .), k - 1) for every a and
//       draw, and L(x, k) <= R(x, a0) + gamma * L(step(x, a0, .), k - 1) for
//       the blind policy's action a0. The conformance kit checks both on
//       sampled states.
//
//   int frontier_policy_count() const;
//   double frontier_policy_value(const State& x, int k) const;
//       L_k(x), k < frontier_policy_count() <= kMaxFrontierPolicies: a lower
//       bound on the expected discounted return of the k-th of a few fixed
//       policies of the POMDP, started from the state x of a posterior at
//       the tree's deepest level d in place of its last decision. A policy
//       here may act on the observations it makes itself ("walk into the
//       light, read, walk back as far as the reading says"), but not on the
//       belief the tree hands it, so its value from a belief is the belief's
//       mean of a function of the state. The leaf value becomes
//           V(b_d) = max( max_a r(b_d, a) + gamma * E[h(x)],  max_k E_{x ~ b_d}[L_k(x)] ),
//       a maximum of functions linear in the belief, as the actions' terms
//       are: the robot may end the tree with a last action or by handing over
//       to one of the policies, whichever the belief favours. This is the
//       frontier that values information a policy can use later, which no
//       state-by-state terminal value can (docs/lightdark.md).
// What it does to the guarantees. The planners' bounds treat each policy as
// one more choice of the leaf's decision: the max over the options at an
// original leaf, their max or min at an informed one (docs/algorithm.md
// section 3). The argument of section 3 holds unchanged, so the certified
// bounds bracket the value of the depth-d tree with this leaf, as without
// the hook; and as every option is a policy the robot can run (when h is a
// policy's value or absent), the leaf never claims more than some runnable
// plan earns. A model with frontier policies must have rewards that depend
// on the action (state_only_reward() false). The focused planner bounds a
// policy's option at a leaf it has not built by the extremes of L_k over the
// propagated particles the leaf is made of (docs/algorithm.md section 10).
//
//   double frontier_family_value(const State* x, const double* w, std::size_t n, double total) const;
//   double frontier_family_floor() const;
//       The same leaf option for a family of fixed policies too large to
//       list (e.g. every tour through a subset of places, in a fixed order,
//       then home), whose best member the model finds itself: the value is
//           max over the family's policies pi of sum_m w_m V_pi(x_m) / total,
//       with V_pi(x) a lower bound on pi's expected discounted return from x,
//       as L_k above, and `total` the sum of the n weights. Each member is
//       linear in the belief, so the leaf stays a maximum of linear functions
//       (the engine calls the hook with one state, weight 1, at an informed
//       leaf: the family's max for ub). The floor is a lower bound on every
//       member's V_pi(x) for every x; the certified lb's min rule takes it in
//       place of the family's min, which no search would find as cheaply. The
//       same requirements as for frontier policies hold (rewards that depend
//       on the action); the focused planner bounds the option by the largest
//       single-state value over the propagated particles, and by the floor.
//
//   double frontier_family_bound(const State& x) const;
//       Optional, with a family: at least every member's V_pi(x) from the
//       single state x, and cheaper than frontier_family_value(&x, ..., 1)
//       (e.g. the value with everything known). The focused planner takes
//       its largest over a node's propagated particles as the family's upper
//       end at a leaf it has not built; without it, the family's own value
//       of each particle alone.
#include <cstddef>

#include "sextant/model/generative_model.hpp"

namespace sextant::model {

template <typename M>
concept HasTerminalValue = requires(const M& m, const typename M::State& x) {
  { m.terminal_value(x) } -> std::convertible_to<double>;
};

// The range of a terminal value over every state (terminal_value_range).
struct ValueRange {
  double lo = 0.0;
  double hi = 0.0;
};

template <typename M>
concept HasTerminalValueRange = HasTerminalValue<M> && requires(const M& m) {
  { m.terminal_value_range() } -> std::convertible_to<ValueRange>;
};

template <typename M>
concept HasUpperBound = requires(const M& m, const typename M::State& x, int steps_to_go) {
  { m.upper_bound(x, steps_to_go) } -> std::convertible_to<double>;
};

template <typename M>
concept HasLowerBound = requires(const M& m, const typename M::State& x, int steps_to_go) {
  { m.lower_bound(x, steps_to_go) } -> std::convertible_to<double>;
};

// The most frontier policies a model may give: the engine caches their values
// for the propagated particles of the deepest level.
inline constexpr int kMaxFrontierPolicies = 16;

template <typename M>
concept HasFrontierPolicies = requires(const M& m, const typename M::State& x, int k) {
  { m.frontier_policy_count() } -> std::convertible_to<int>;
  { m.frontier_policy_value(x, k) } -> std::convertible_to<double>;
};

template <typename M>
concept HasFrontierFamily = requires(const M& m, const typename M::State* x, const double* w, std::size_t n,
                                     double total) {
  { m.frontier_family_value(x, w, n, total) } -> std::convertible_to<double>;
  { m.frontier_family_floor() } -> std::convertible_to<double>;
};

template <typename M>
concept HasFrontierFamilyBound = HasFrontierFamily<M> && requires(const M& m, const typename M::State& x) {
  { m.frontier_family_bound(x) } -> std::convertible_to<double>;
};

// Either kind of leaf option beyond the actions: what needs rewards that
// depend on the action, and what the focused planner bounds at its leaves.
template <typename M>
concept HasLeafPolicies = HasFrontierPolicies<M> || HasFrontierFamily<M>;

}  // namespace sextant::model
