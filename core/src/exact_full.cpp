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

// Observation z's term of E_z[V(b_z)] under (belief, a), whose prediction is
// in scratch.predicted; 0 for an observation of probability 0 (the sum skips it).
double observation_term(const TabularPomdp& m, int a, int z, int remaining, Op op, std::span<double> workspace,
                        int level, const Level& scratch) {
  const double pz = observation_joint(m, a, z, scratch.predicted, scratch.child);
  if (pz <= 0.0) return 0.0;
  if (remaining == 1) {
    // The child is a leaf: P(z) * op_a' r(b_z, a') = op_a' sum_x' joint(x') R(x',a'),
    // so the posterior need not be normalised.
    return last_decision_value(m, scratch.child, op);
  }
  const double inv = 1.0 / pz;
  for (double& p : scratch.child) p *= inv;
  return pz * node_value(m, scratch.child, remaining - 1, op, workspace, level + 1);
}

double action_value(const TabularPomdp& m, std::span<const double> belief, int a, int remaining, Op op,
                    std::span<double> workspace, int level) {
  const double reward = expected_reward(m, belief, a);
  if (remaining == 0) return reward;
  const Level scratch = level_of(workspace, m.num_states, level);
  predict(m, a, belief, scratch.predicted);
  double future = 0.0;
  for (int z = 0; z < m.num_observations; ++z) {
    future += observation_term(m, a, z, remaining, op, workspace, level, scratch);
  }
  return reward + m.discount * future;
}

// The root's children as tasks: task a * Z + z computes observation z's term
// under root action a in its worker's workspace.
class RootTerms final : public TaskBatch {
 public:
  RootTerms(const TabularPomdp& m, int depth, std::span<const std::span<double>> workspaces, std::span<double> slots)
      : m_(m), depth_(depth), workspaces_(workspaces), slots_(slots) {}
  void run(std::size_t task, std::size_t worker) override {
    const int a = static_cast<int>(task / static_cast<std::size_t>(m_.num_observations));
    const int z = static_cast<int>(task % static_cast<std::size_t>(m_.num_observations));
    const std::span<double> workspace = workspaces_[worker];
    const Level scratch = level_of(workspace, m_.num_states, 0);
    predict(m_, a, m_.initial_belief, scratch.predicted);
    slots_[task] = observation_term(m_, a, z, depth_, Op::max, workspace, 0, scratch);
  }

 private:
  const TabularPomdp& m_;
  int depth_;
  std::span<const std::span<double>> workspaces_;
  std::span<double> slots_;
};

bool fits(const TabularPomdp& m, int depth, std::span<double> q, std::span<double> workspace) {
  return depth >= 0 && q.size() >= static_cast<std::size_t>(m.num_actions) &&
         workspace.size() >= full_workspace_doubles(m.num_states, depth) &&
         m.initial_belief.size() == static_cast<std::size_t>(m.num_states);
}

}  // namespace

Status solve_full(const TabularPomdp& m, int depth, std::span<double> q, std::span<double> workspace) {
  if (!fits(m, depth, q, workspace)) return Status::invalid_argument;
  for (int a = 0; a < m.num_actions; ++a) {
    q[static_cast<std::size_t>(a)] = action_value(m, m.initial_belief, a, depth, Op::max, workspace, 0);
  }
  return Status::ok;
}

Status solve_full(const TabularPomdp& m, int depth, std::span<double> q, Executor& executor,
                  std::span<const std::span<double>> workspaces, std::span<double> slots) {
  const auto A = static_cast<std::size_t>(m.num_actions);
  const auto Z = static_cast<std::size_t>(m.num_observations);
  if (workspaces.size() < executor.workers() || slots.size() < A * Z) return Status::invalid_argument;
  for (std::size_t w = 0; w < executor.workers(); ++w) {
    if (!fits(m, depth, q, workspaces[w])) return Status::invalid_argument;
  }
  if (depth == 0) return solve_full(m, depth, q, workspaces[0]);
  RootTerms terms(m, depth, workspaces, slots);
  executor.run(terms, A * Z);
  for (std::size_t a = 0; a < A; ++a) {
    // action_value's sum, in its order, over the tasks' terms.
    double future = 0.0;
    for (std::size_t z = 0; z < Z; ++z) future += slots[a * Z + z];
    q[a] = expected_reward(m, m.initial_belief, static_cast<int>(a)) + m.discount * future;
  }
  return Status::ok;
}

double original_action_value(const TabularPomdp& m, std::span<const double> belief, int a, int t, int depth, Op op,
                             std::span<double> workspace) {
  return action_value(m, belief, a, depth - t, op, workspace, 0);
}

}  // namespace sextant::exact
