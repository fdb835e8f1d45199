#include "sextant/pomdp/belief_ops.hpp"

namespace sextant::exact {

void predict(const TabularPomdp& m, int a, std::span<const double> belief, std::span<double> predicted) {
  const int S = m.num_states;
  for (int x = 0; x < S; ++x) predicted[static_cast<std::size_t>(x)] = 0.0;
  for (int x = 0; x < S; ++x) {
    const double bx = belief[static_cast<std::size_t>(x)];
    if (!(bx > 0.0)) continue;  // exact zeros are common (delta beliefs)
    const std::span<const double> row = m.transition_row(a, x);
    for (int y = 0; y < S; ++y) predicted[static_cast<std::size_t>(y)] += bx * row[static_cast<std::size_t>(y)];
  }
}

double expected_reward(const TabularPomdp& m, std::span<const double> belief, int a) {
  double r = 0.0;
  for (int x = 0; x < m.num_states; ++x) r += belief[static_cast<std::size_t>(x)] * m.R(x, a);
  return r;
}

double observation_joint(const TabularPomdp& m, int a, int z, std::span<const double> predicted,
                         std::span<double> unnormalised) {
  double total = 0.0;
  for (int y = 0; y < m.num_states; ++y) {
    const double p = predicted[static_cast<std::size_t>(y)] * m.O(a, y, z);
    unnormalised[static_cast<std::size_t>(y)] = p;
    total += p;
  }
  return total;
}

double last_decision_value(const TabularPomdp& m, std::span<const double> belief, Op op) {
  double best = expected_reward(m, belief, 0);
  for (int a = 1; a < m.num_actions; ++a) best = combine(op, best, expected_reward(m, belief, a));
  return best;
}

}  // namespace sextant::exact
