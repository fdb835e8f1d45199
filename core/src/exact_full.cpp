#include "sextant/pomdp/exact_full.hpp"

namespace sextant::exact {
namespace {

// One level of scratch: the predicted belief and a child's posterior.
struct Level {
  std::span<double> predicted;
  std::span<double> child;
};

Level level_of(std::span<double> workspace, int num_states, int level) {
  const auto S = static_cast<std::size_t>(num_states);
  return {workspace.subspan(2 * S * static_cast<std::size_t>(level), S),
          workspace.subspan(2 * S * static_cast<std::size_t>(level) + S, S)};
}

double action_value(const TabularPomdp& m, std::span<const double> belief, int a, int remaining, Op op,
                    std::span<double> workspace, int level);

// V of a posterior node with `remaining` observation levels below it.
double node_value(const TabularPomdp& m, std::span<const double> belief, int remaining, Op op,
                  std::span<double> workspace, int level) {
  if (remaining == 0) return last_decision_value(m, belief, op);
  double best = action_value(m, belief, 0, remaining, op, workspace, level);
  for (int a = 1; a < m.num_actions; ++a) {
    best = combine(op, best, action_value(m, belief, a, remaining, op, workspace, level));
  }
  return best;
}

double action_value(const TabularPomdp& m, std::span<const double> belief, int a, int remaining, Op op,
                    std::span<double> workspace, int level) {
  const double reward = expected_reward(m, belief, a);
  if (remaining == 0) return reward;
  const Level scratch = level_of(workspace, m.num_states, level);
  predict(m, a, belief, scratch.predicted);
  double future = 0.0;
  for (int z = 0; z < m.num_observations; ++z) {
    const double pz = observation_joint(m, a, z, scratch.predicted, scratch.child);
    if (pz <= 0.0) continue;
    if (remaining == 1) {
      // The child is a leaf: P(z) * op_a' r(b_z, a') = op_a' sum_x' joint(x') R(x',a'),
      // so the posterior need not be normalised.
      future += last_decision_value(m, scratch.child, op);
      continue;
    }
    const double inv = 1.0 / pz;
    for (double& p : scratch.child) p *= inv;
    future += pz * node_value(m, scratch.child, remaining - 1, op, workspace, level + 1);
  }
  return reward + m.discount * future;
}

}  // namespace

Status solve_full(const TabularPomdp& m, int depth, std::span<double> q, std::span<double> workspace) {
  if (depth < 0 || q.size() < static_cast<std::size_t>(m.num_actions) ||
      workspace.size() < full_workspace_doubles(m.num_states, depth) ||
      m.initial_belief.size() != static_cast<std::size_t>(m.num_states)) {
    return Status::invalid_argument;
  }
  for (int a = 0; a < m.num_actions; ++a) {
    q[static_cast<std::size_t>(a)] = action_value(m, m.initial_belief, a, depth, Op::max, workspace, 0);
  }
  return Status::ok;
}

double original_action_value(const TabularPomdp& m, std::span<const double> belief, int a, int t, int depth, Op op,
                             std::span<double> workspace) {
  return action_value(m, belief, a, depth - t, op, workspace, 0);
}

}  // namespace sextant::exact
