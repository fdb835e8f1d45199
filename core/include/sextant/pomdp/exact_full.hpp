#pragma once
// The full exact planner: Q*(b0, a) of the depth-L belief tree with every
// propagated node original (tau_Z), by depth-first recursion (docs/algorithm.md
// section 1). Storage is two beliefs per level, nothing per node.
//
// The same recursion with a min in place of the max gives the certified lower
// bound of an all-original subtree that lies below a simplified node
// (section 3); the adaptive planner uses it beyond its stored depth.
#include <cstddef>
#include <span>

#include "sextant/base/executor.hpp"
#include "sextant/base/status.hpp"
#include "sextant/pomdp/belief_ops.hpp"
#include "sextant/pomdp/tabular_pomdp.hpp"

namespace sextant::exact {

// Doubles of workspace the recursion needs for `depth` levels.
constexpr std::size_t full_workspace_doubles(int num_states, int depth) {
  return static_cast<std::size_t>(2 * (depth + 1)) * static_cast<std::size_t>(num_states);
}

// Q*(b0, a) for every action into q (size >= num_actions). depth = L >= 0.
// invalid_argument when a size does not fit.
Status solve_full(const TabularPomdp& m, int depth, std::span<double> q, std::span<double> workspace);

// solve_full with the root's (action, observation) children as tasks on
// `executor`: worker w recurses in workspaces[w] (each at least
// full_workspace_doubles(S, depth); one per executor worker), and task
// a * Z + z leaves its term in slots[a * Z + z] (at least A * Z doubles). The
// terms are summed in the serial loop's order, so q is the serial q bit for
// bit. invalid_argument when a size does not fit.
Status solve_full(const TabularPomdp& m, int depth, std::span<double> q, Executor& executor,
                  std::span<const std::span<double>> workspaces, std::span<double> slots);

// Value of the all-original subtree under (belief, action) whose posterior
// node sits at level t of a depth-L tree: r(b,a) + gamma E_z[V(b_z)], with `op`
// taken at every decision below. workspace: full_workspace_doubles(S, L - t).
double original_action_value(const TabularPomdp& m, std::span<const double> belief, int a, int t, int depth, Op op,
                             std::span<double> workspace);

}  // namespace sextant::exact
