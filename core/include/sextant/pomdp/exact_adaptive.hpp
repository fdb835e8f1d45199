#pragma once
// The adaptive exact planner: an adaptive observation topology belief tree on
// a discrete POMDP with certified upper and lower bounds on Q*(b0, a), refined
// until one root action provably wins (docs/algorithm.md sections 2-5, 7).
//
// The tree is pool-allocated. A propagated node p = (posterior u, action a)
// is original (beta = 1: observation children) or simplified (beta = 0: the
// next state is revealed, state children). Nodes do not store beliefs: a
// node's belief is regenerated along its path from the root when needed.
//
// Simplified nodes whose subtree is entirely simplified ("collapsed") store no
// children: their bounds come from two finite-horizon MDP tables,
//   V+_t(x) = max_a [R(x,a) + gamma sum_x' T(x'|x,a) V+_{t+1}(x')]
//   V-_t(x) = min_a [ ...                            V-_{t+1}(x')],
// the values of the best and the worst policy once the state is known. These
// are exactly the ub and certified lb of a fully simplified subtree. Original
// nodes deeper than the stored depth are evaluated by the full recursion.
//
// Refinement switches collapsed simplified nodes to original only. That keeps
// both bounds monotone: observing z and then the state is worth no more than
// the state now (ub shrinks), and min_a of an expectation is at least the
// expectation of min_a (lb grows).
#include <cstddef>
#include <cstdint>
#include <span>

#include "sextant/base/deadline.hpp"
#include "sextant/base/executor.hpp"
#include "sextant/base/pool.hpp"
#include "sextant/base/random.hpp"
#include "sextant/pomdp/belief_ops.hpp"
#include "sextant/pomdp/exact_adaptive_types.hpp"
#include "sextant/pomdp/exact_full.hpp"
#include "sextant/pomdp/exact_profiles.hpp"
#include "sextant/pomdp/tabular_pomdp.hpp"

namespace sextant::exact {

// The strategies' initial topology: each propagated node on an all-original
// path starts original with probability `fraction` (a pure function of the
// seed and the node's path). Nothing below a simplified node is original.
class FractionTopology final : public TopologyInit {
 public:
  FractionTopology(double fraction, std::uint64_t seed) : fraction_(fraction), seed_(seed) {}
  [[nodiscard]] bool original(const PropagatedSite& site) const override {
    if (site.informed) return false;
    if (fraction_ >= 1.0) return true;
    if (fraction_ <= 0.0) return false;
    return RandomStream(seed_, site.key, Purpose::topology).uniform(0) < fraction_;
  }
  [[nodiscard]] bool originals_below_simplified() const override { return false; }

 private:
  double fraction_;
  std::uint64_t seed_;
};

template <class Profile>
class AdaptiveExactPlanner {
  static_assert(fits_exact_planner<Profile>());

 public:
  static constexpr int kMaxStates = Profile::kMaxStates;
  static constexpr int kMaxActions = Profile::kMaxActions;
  static constexpr int kMaxDepth = Profile::kMaxDepth;

 private:
  static constexpr std::size_t kBeliefLevels = static_cast<std::size_t>(kMaxDepth) + 2;

 public:
  // One worker's scratch for the parallel refinement: the beliefs along a
  // path and the on-demand recursion, as the planner's own.
  struct WorkerScratch {
    double beliefs[kBeliefLevels * kMaxStates];
    double predicted[kBeliefLevels * kMaxStates];
    double recursion[full_workspace_doubles(kMaxStates, kMaxDepth + 1)];
    Handle path[kMaxDepth + 2];
  };
  // The parallel workspace, allocated by the caller before planning. The
  // nodes one iteration switches are independent (each is a collapsed leaf
  // of the stored tree), so their new values are computed as tasks, task i
  // into values[i * stride, (i + 1) * stride), and then put into the tree in
  // the serial order: the same nodes, handles and numbers as without it.
  struct Workers {
    Executor* executor = nullptr;
    std::span<WorkerScratch> scratch;  // one per executor worker
    std::span<double> values;          // at least switch_values_doubles(model, options)
  };
  // Doubles of Workers::values a plan call with these needs.
  static std::size_t switch_values_doubles(const TabularPomdp& model, const AdaptiveOptions& options) {
    return static_cast<std::size_t>(options.switch_per_iteration > 0 ? options.switch_per_iteration : 0) *
           switch_stride(model);
  }

  // Plans from the model's initial belief. The observer (may be null) sees
  // every iteration, iteration 0 being the initial topology. With workers,
  // each iteration's switches are evaluated on their executor; a workspace
  // that does not fit gives Outcome::invalid.
  AdaptiveResult plan(const TabularPomdp& model, const AdaptiveOptions& options, const Deadline& deadline,
                      IterationObserver* observer, Workers* workers = nullptr) {
    const FractionTopology init(options.initial_original_fraction, options.seed);
    return plan_from(model, options, init, deadline, observer, workers);
  }

  // Plans from a caller-chosen initial topology (tests, and reproducing
  // particular trees such as the counterexample of docs/algorithm.md section 3).
  AdaptiveResult plan_from(const TabularPomdp& model, const AdaptiveOptions& options, const TopologyInit& init,
                           const Deadline& deadline, IterationObserver* observer, Workers* workers = nullptr);

  // Root bounds after the last plan call, one per action.
  std::span<const double> root_ub() const { return {root_ub_, static_cast<std::size_t>(num_actions_)}; }
  std::span<const double> root_lb() const { return {root_lb_, static_cast<std::size_t>(num_actions_)}; }

  // Checks whether a model and options fit the compiled capacities.
  static bool fits(const TabularPomdp& model, const AdaptiveOptions& options) {
    return model.num_states >= 1 && model.num_states <= kMaxStates && model.num_actions >= 1 &&
           model.num_actions <= kMaxActions && options.depth >= 0 && options.depth <= kMaxDepth &&
           options.switch_per_iteration >= 1 && options.switch_per_iteration <= Profile::kMaxSwitchPerIteration &&
           options.max_iterations >= 0 && options.initial_original_fraction >= 0.0 &&
           options.initial_original_fraction <= 1.0 &&
           model.initial_belief.size() == static_cast<std::size_t>(model.num_states);
  }

 private:
  struct PosteriorNode {
    std::uint64_t key = 0;
    double prob = 1.0;   // P(this child | parent propagated node)
    double reach = 1.0;  // P(reaching this node from the root)
    double v_ub = 0.0;
    double v_lb = 0.0;
    Handle parent;           // propagated node above (invalid at the root)
    Handle first_prop;       // propagated children, one per action, in action order
    Handle next_sibling;     // next child of the same propagated node
    std::int32_t label = 0;  // observation z (original edge) or state x' (simplified edge)
    std::uint8_t depth = 0;
    bool delta = false;     // reached by a simplified edge: the belief is delta(label)
    bool informed = false;  // a simplified node lies on the path above
    bool lb_min = false;    // the lower bound takes min over actions here
  };

  struct PropagatedNode {
    double reward = 0.0;  // r(b_u, a)
    double ub = 0.0;
    double lb = 0.0;
    Handle parent;       // posterior node u
    Handle first_child;  // stored children (none when collapsed or deeper than the stored depth)
    Handle next_prop;    // the propagated node of the next action
    std::int16_t action = 0;
    bool original = false;  // beta
  };

  // Trivial on purpose: the candidate array is large and needs no set-up.
  struct Candidate {
    std::uint32_t prop;  // Handle::index of the propagated node
    double score;
    int depth;
  };

  // --- set-up -------------------------------------------------------------
  void build_value_tables();
  AdaptiveResult invalid_result() const {
    AdaptiveResult r;
    r.outcome = Outcome::invalid;
    return r;
  }

  // --- beliefs ------------------------------------------------------------
  std::span<double> belief_at(int level) {
    return {beliefs_ + static_cast<std::size_t>(level) * kMaxStates, static_cast<std::size_t>(num_states_)};
  }
  std::span<double> predicted_at(int level) {
    return {predicted_ + static_cast<std::size_t>(level) * kMaxStates, static_cast<std::size_t>(num_states_)};
  }
  // Where a walk down a path keeps its beliefs: the planner's own arrays, or
  // a worker's scratch.
  struct Levels {
    double* beliefs;
    double* predicted;
    Handle* path;
    std::span<double> recursion;
  };
  Levels own_levels() { return {beliefs_, predicted_, path_, {recursion_, sizeof(recursion_) / sizeof(double)}}; }
  static Levels levels_of(WorkerScratch& s) {
    return {s.beliefs, s.predicted, s.path, {s.recursion, sizeof(s.recursion) / sizeof(double)}};
  }
  std::span<double> level(double* base, int index) const {
    return {base + static_cast<std::size_t>(index) * kMaxStates, static_cast<std::size_t>(num_states_)};
  }
  // Writes the belief of posterior node u into belief_at(depth(u)).
  void regenerate_belief(Handle u) { regenerate_into(u, own_levels()); }
  // The same into s.beliefs; reads the tree only.
  void regenerate_into(Handle u, const Levels& s) const;
  static void set_delta(std::span<double> belief, int x) {
    for (double& p : belief) p = 0.0;
    belief[static_cast<std::size_t>(x)] = 1.0;
  }

  // --- tree building and evaluation ----------------------------------------
  // Creates u's propagated children and evaluates u's subtree. The belief of
  // u is in belief_at(depth). Returns false when the pool ran out.
  bool expand_posterior(Handle u, const TopologyInit& init, bool& any_original);
  bool evaluate_propagated(Handle p, const TopologyInit& init, bool& any_original);
  bool materialize_children(Handle p, const TopologyInit& init, bool& any_original);
  void collapse_values(PropagatedNode& node, int depth) {
    collapse_into(node.reward, predicted_at(depth), depth, posteriors_[node.parent].informed, node.ub, node.lb);
  }
  void collapse_into(double reward, std::span<const double> pred, int depth, bool informed, double& ub,
                     double& lb) const;
  void on_demand_original_values(PropagatedNode& node, int depth, bool children_min) {
    on_demand_into(belief_at(depth), node.action, depth, children_min, own_levels().recursion, node.ub, node.lb);
  }
  void on_demand_into(std::span<const double> belief, int action, int depth, bool children_min, std::span<double> work,
                      double& ub, double& lb) const;
  void combine_posterior(PosteriorNode& u);
  bool combine_propagated(PropagatedNode& p);  // from stored children; returns whether (ub, lb) changed
  void release_children(Handle p);
  bool children_lb_min(const PosteriorNode& u, const PropagatedNode& p) const {
    return lb_rule_ == LbRule::paper ? !p.original : (u.informed || !p.original);
  }
  std::size_t children_needed(const PropagatedNode& p, int depth);
  // Whether the pools hold n new posteriors of depth `depth` + 1 and their
  // propagated nodes; marks the session capacity-limited when not.
  bool room_for_children(std::size_t n, int depth);
  // Allocates posterior `label` of propagated node p (key: p's), with
  // probability prob given p, and links it first among p's children.
  Handle attach_child(Handle p, std::uint64_t key, bool delta, int label, double prob, bool informed, bool lb_min);

  // --- refinement ---------------------------------------------------------
  bool switch_to_original(Handle p);
  // The parallel refinement (exact_adaptive_switch.hpp): compute_switch
  // writes what switch_to_original would compute for p, reading the tree
  // only; apply_switch puts it into the tree exactly as switch_to_original.
  static std::size_t switch_stride(const TabularPomdp& model) {
    const std::size_t per_child = 3 + 3 * static_cast<std::size_t>(model.num_actions > 0 ? model.num_actions : 0);
    const std::size_t children = static_cast<std::size_t>(model.num_observations > 0 ? model.num_observations : 0);
    return children * per_child > 2 ? children * per_child : 2;
  }
  class SwitchBatch;
  bool workers_fit(const Workers& w, const TabularPomdp& model, const AdaptiveOptions& options) const;
  std::size_t switch_in_parallel(const Candidate* chosen, std::size_t n, Workers& workers);
  void compute_switch(Handle p, const Levels& s, std::span<double> out) const;
  bool apply_switch(Handle p, std::span<const double> in);
  void propagate_up(Handle p);
  // Candidates are the collapsed simplified nodes with a gap. Their scores
  // never change, so they wait in a max-heap (gap) or a bag (random) and each
  // switch costs O(log n), not a scan of the tree.
  static bool ranks_before(const Candidate& a, const Candidate& b);
  void push_candidate(Handle p);
  void push_candidates_below(Handle u);
  Candidate pop_best();
  bool dominated(Handle p) const;
  std::size_t select_gap(Candidate* out, std::size_t k);
  std::size_t select_random(Candidate* out, std::size_t k, int iteration);
  bool is_candidate(const PropagatedNode& p) const { return !p.original && !p.first_child.valid() && p.ub > p.lb; }

  // --- the root -----------------------------------------------------------
  void read_root();
  int leader() const;
  bool separated(int a_bar) const;
  void fill_result(AdaptiveResult& r) const;

  // The model and options of the current plan call.
  const TabularPomdp* model_ = nullptr;
  int num_states_ = 0;
  int num_actions_ = 0;
  int depth_ = 0;  // L: observation levels below the root
  int stored_depth_ = 0;
  double gamma_ = 1.0;
  LbRule lb_rule_ = LbRule::certified;
  std::uint64_t seed_ = 1;
  bool prune_dominated_ = true;
  Strategy strategy_ = Strategy::gap;

  Pool<PosteriorNode, Profile::kMaxPosteriorNodes> posteriors_;
  Pool<PropagatedNode, Profile::kMaxPropagatedNodes> propagated_;
  Handle root_;
  std::size_t original_nodes_ = 0;
  bool capacity_limited_ = false;

  double v_max_[(kMaxDepth + 1) * kMaxStates] = {};
  double v_min_[(kMaxDepth + 1) * kMaxStates] = {};
  double v_fixed_[kMaxActions * (kMaxDepth + 1) * kMaxStates] = {};  // lb rule "blind" only
  double beliefs_[kBeliefLevels * kMaxStates] = {};
  double predicted_[kBeliefLevels * kMaxStates] = {};
  double joint_[kMaxStates] = {};
  double recursion_[full_workspace_doubles(kMaxStates, kMaxDepth + 1)] = {};
  double root_ub_[kMaxActions] = {};
  double root_lb_[kMaxActions] = {};
  Handle path_[kMaxDepth + 2] = {};
  double discount_powers_[kMaxDepth + 1] = {};
  Candidate candidates_[Profile::kMaxPropagatedNodes];  // written before read
  std::size_t candidate_count_ = 0;
};

}  // namespace sextant::exact

#include "sextant/pomdp/exact_adaptive_impl.hpp"
#include "sextant/pomdp/exact_adaptive_switch.hpp"
