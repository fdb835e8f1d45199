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
#include "sextant/model/generative_model.hpp"

namespace sextant::model {

template <typename M>
concept HasTerminalValue = requires(const M& m, const typename M::State& x) {
  { m.terminal_value(x) } -> std::convertible_to<double>;
};

}  // namespace sextant::model
