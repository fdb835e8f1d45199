#pragma once
// The adaptive sparse-sampling planner (docs/algorithm.md sections 2-7): the
// sparse-sampling tree of the full planner with a topology beta on its
// propagated nodes. A simplified node (beta = 0) has the children delta(x_j)
// (the full-observability model o = x'), built by moving one particle each;
// everything below a delta is O(1) per node. The root bounds ub_hat / lb_hat
// follow section 3 (certified rule: min below the first simplified node; the
// paper's rule as an option). While the root actions are not separated,
// simplified nodes are switched back to original (strategy random or gap)
// and only their subtrees are recomputed, then the change is walked up.
//
// Memory (section 7): posterior nodes above the stored depth live in a fixed
// pool (their per-action r, ub, lb and the beta of their propagated nodes);
// deeper subtrees are recomputed from their random streams, and particle sets
// are regenerated along a path when a node is switched. The topology of an
// unstored node is the initial rule (a hash of its key), so only stored nodes
// can be switched. Because every draw is keyed by the node, the planner at
// tau_Z (initial fraction 1) reproduces the full planner number for number.
//
// This file builds the tree, evaluates it and switches its nodes; which nodes
// to switch (the candidate scores, the scan, the gap and random choices) is
// adaptive_candidates.hpp's, which only reads the bounds stored here.
// Evaluation and switching stay together: a switch is an evaluation of one
// subtree followed by the walk up its path, on the same pool and engine.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "sextant/base/deadline.hpp"
#include "sextant/base/fixed_vector.hpp"
#include "sextant/base/pool.hpp"
#include "sextant/sparse/adaptive_candidates.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_limits.hpp"
#include "sextant/sparse/sparse_engine.hpp"
#include "sextant/sparse/workers.hpp"

namespace sextant::sparse {

template <model::GenerativeModel Model, typename Profile>
class AdaptiveSparsePlanner {
  static constexpr int kA = Profile::kMaxActions;
  static_assert(fits_sparse_engine<Profile>());  // beta_mask: kA <= 16 (profile_limits.hpp)
  // One bit per action: a byte for the profiles of up to 8 actions (the node
  // layout, and so the memory figures, of those profiles stay as they were),
  // 16 bits for larger action sets such as RockSample's.
  using ActionMask = std::conditional_t<(kA <= 8), std::uint8_t, std::uint16_t>;
  using Engine = SparseEngine<Model, Profile>;
  struct Bounds;

 public:
  using State = typename Model::State;
  using Result = SparseResult<kA>;
  using Record = IterationRecord<kA>;
  static constexpr const char* kName = "adaptive";  // reports name the planner by this

  // A stored posterior. The fields its candidate scores are computed from
  // come first (refresh_scores).
  struct TreeNode {
    std::uint64_t key = 0;
    std::uint8_t depth = 0;
    std::uint8_t root_action = 0;
    ActionMask beta_mask = 0;  // bit a: propagated node (this, a) is original
    bool informed = false;
    std::uint8_t parent_action = 0;
    double ub[kA] = {};
    double lb[kA] = {};
    double v_ub = 0.0;
    double v_lb = 0.0;
    Handle parent{};
    std::uint32_t child_index = 0;
    Handle children[kA] = {};  // first of C consecutive children; invalid when not stored
    double r[kA] = {};
    std::uint64_t original[kA] = {};  // original propagated nodes in the subtree of (this, a)
    double g[kA] = {};                // lb rule blind: the value of repeating action a from this node
  };

  // The parallel workspace (sparse/workers.hpp): the C children of the
  // propagated node a session evaluates from its top (each root action at
  // iteration 0, each switched node later) are the tasks, summed in child
  // order as the serial loop does.
  using Workers = SparseWorkers<Engine, Bounds, static_cast<std::size_t>(Profile::kMaxObsSamples)>;

  // One planning session from `root`. With `workers` (attached to an
  // executor) the subtrees below each evaluated node are tasks on its
  // workers; the result is the same. The deadline is read only during the
  // call, and must be a named object: a temporary deadline does not bind (the
  // overload without one runs to completion). The observer (may be null) sees
  // every iteration, iteration 0 being the initial topology.
  template <std::size_t M>
  Result plan(const Model& model, const ParticleBelief<State, M>& root, const SparseParams& params,
              const Deadline& deadline, IterationObserver* observer = nullptr, Workers* workers = nullptr) {
    const typename SparseEngine<Model, Profile>::Session session(engine_);
    Result result;
    records_.clear();
    Workers* const parallel = workers != nullptr && workers->attached() ? workers : nullptr;
    if (!engine_.begin(model, params, deadline) || root.size() == 0 || params.switch_per_iteration < 1 ||
        params.max_iterations < 0 || params.stored_depth < 0 || params.initial_original_depth < 0 ||
        !(params.initial_original_fraction >= 0.0) || !(params.initial_original_fraction <= 1.0)) {
      result.status = Status::invalid_argument;
      return result;
    }
    engine_.set_root(root);
    const int num_actions = engine_.num_actions();
    result.num_actions = num_actions;
    stored_depth_ = params.stored_depth == 0 ? Profile::kMaxStoredDepth : params.stored_depth;
    if (stored_depth_ > Profile::kMaxStoredDepth) stored_depth_ = Profile::kMaxStoredDepth;
    if (stored_depth_ > params.depth) stored_depth_ = params.depth;
    // With a state-only reward the deepest level is never switched (section
    // 5), so posteriors at depth d - 1 hold nothing to switch: not storing
    // them saves |A|^(d-1) C^(d-1) node writes per session (40,000 at d = 3,
    // C = 50) and the pool they would fill.
    last_switchable_depth_ = engine_.state_only() ? params.depth - 1 : params.depth;
    if (stored_depth_ > last_switchable_depth_) stored_depth_ = last_switchable_depth_;
    build_tree();
    result.total_nodes = count_propagated_nodes(params.depth, params.obs_samples, num_actions);
    result.stored_nodes = stored_count_;
    result.pool_exhausted = pool_exhausted_;
    result.guarantee = theorem3_guarantee(params.depth, params.obs_samples, num_actions, model.max_abs_reward(),
                                          model.discount(), params.guarantee_confidence);

    // Iteration 0: the initial topology.
    poll_deadline_ = true;
    const Bounds root_bounds = posterior(engine_, 0, kSparseRootKey, false, Handle{0}, parallel);
    poll_deadline_ = false;
    if (engine_.aborted()) {
      result.status = Status::deadline_reached;
      result.outcome = Outcome::deadline;
      result.bounds_valid = false;
      return result;
    }
    total_original_ = root_bounds.original;
    record();
    notify(observer, 0, 0);

    const int max_iterations =
        params.max_iterations < Profile::kMaxIterations ? params.max_iterations : Profile::kMaxIterations;
    int iteration = 0;
    for (;;) {
      if (params.stop_at_separation && separated()) {
        result.outcome = Outcome::separated;
        break;
      }
      if (iteration >= max_iterations) {
        result.outcome = Outcome::iteration_budget;
        result.status = Status::budget_exhausted;
        break;
      }
      if (deadline.expired()) {
        result.outcome = Outcome::deadline;
        result.status = Status::deadline_reached;
        break;
      }
      if (!candidates_.collect(params, pool_[Handle{0}], leader(), num_actions, last_switchable_depth_)) {
        if (separated()) {
          result.outcome = Outcome::separated;
        } else if (pool_exhausted_) {
          result.outcome = Outcome::pool_exhausted;
          result.status = Status::capacity_exceeded;
        } else if (stored_depth_ < last_switchable_depth_) {
          result.outcome = Outcome::stored_depth_limit;
          result.status = Status::budget_exhausted;
        } else {
          result.outcome = Outcome::tie;  // tau_Z within the tree and still overlapping: equal estimates
        }
        break;
      }
      const std::size_t chosen = candidates_.choose(params, iteration);
      // A switch recomputes a whole subtree (at d = 4 a depth-1 one holds
      // millions of nodes), so the deadline is also polled inside it.
      poll_deadline_ = true;
      std::size_t committed = 0;
      while (committed < chosen &&
             switch_to_original(candidates_[committed].node, candidates_[committed].action, parallel)) {
        ++committed;
      }
      poll_deadline_ = false;
      if (committed > 0) {
        ++iteration;
        record();
        notify(observer, iteration, committed);
      }
      if (engine_.aborted()) {
        result.outcome = Outcome::deadline;
        result.status = Status::deadline_reached;
        break;
      }
    }

    const TreeNode& r = pool_[Handle{0}];
    result.iterations = iteration;
    result.original_nodes = total_original_;
    result.action = leader();
    double rival = -std::numeric_limits<double>::infinity();
    for (int a = 0; a < num_actions; ++a) {
      result.ub[a] = r.ub[a];
      result.lb[a] = r.lb[a];
      result.q[a] = 0.5 * (r.ub[a] + r.lb[a]);
      if (a != result.action && r.ub[a] > rival) rival = r.ub[a];
    }
    result.regret_bound = num_actions > 1 ? rival - r.lb[result.action] : 0.0;
    result.certified = result.outcome == Outcome::separated &&
                       (params.lb_rule == LbRule::certified || params.lb_rule == LbRule::blind);
    return result;
  }

  template <std::size_t M>
  Result plan(const Model& model, const ParticleBelief<State, M>& root, const SparseParams& params) {
    const NoDeadline none;
    return plan(model, root, params, none);
  }
  template <std::size_t M>
  Result plan(const Model& model, const ParticleBelief<State, M>& root, const SparseParams& params,
              const Deadline&& deadline, IterationObserver* observer = nullptr, Workers* workers = nullptr) = delete;

  // Root bounds of iteration 0, 1, ... of the last session.
  std::span<const Record> iterations() const { return records_.span(); }
  std::uint64_t weight_failures() const { return engine_.weight_failures(); }
  std::size_t pool_high_water() const { return pool_.high_water(); }
  static constexpr std::size_t kPoolCapacity = Profile::kMaxPoolNodes;

 private:
  struct Bounds {
    double ub = 0.0;
    double lb = 0.0;
    std::uint64_t original = 0;
    // Lb rule blind only. A propagated node (u, a): the value of acting a,
    // then repeating a. A posterior: g[b], the value of repeating b from it.
    double repeat = 0.0;
    double g[kA] = {};
  };

  // --- topology -------------------------------------------------------------

  // The initial beta of propagated node (u, a) at depth k. With a state-only
  // reward the deepest level starts (and stays) simplified unless the whole
  // tree is original: there ub = lb whatever beta is (section 5).
  bool initial_beta(std::uint64_t key_u, int a, int k) const {
    const SparseParams& p = engine_.params();
    if (p.initial_original_fraction >= 1.0) return true;
    if (k == p.depth - 1 && engine_.state_only()) return false;
    if (k < p.initial_original_depth) return true;
    if (p.initial_original_fraction <= 0.0) return false;
    const RandomStream s(p.seed, propagated_key(key_u, a), Purpose::topology);
    return s.uniform(0) < p.initial_original_fraction;
  }

  bool switchable(const TreeNode& n, int a) const {
    if ((n.beta_mask >> a) & 1u) return false;
    return !(n.depth == engine_.params().depth - 1 && engine_.state_only());
  }

  ActionMask initial_mask(std::uint64_t key, int depth) const {
    ActionMask mask = 0;
    for (int a = 0; a < engine_.num_actions(); ++a) {
      if (initial_beta(key, a, depth)) mask = static_cast<ActionMask>(mask | (1u << a));
    }
    return mask;
  }

  // Allocates the stored nodes breadth first; children of (u, a) take C
  // consecutive slots. A full pool leaves the rest unstored (reported).
  void build_tree() {
    pool_.clear();
    pool_exhausted_ = false;
    const SparseParams& p = engine_.params();
    const Handle root = pool_.allocate();
    SEXTANT_CHECK(root.index == 0);
    TreeNode& rn = pool_[root];
    rn.key = kSparseRootKey;
    rn.beta_mask = initial_mask(kSparseRootKey, 0);
    std::uint32_t allocated = 1;
    for (std::uint32_t idx = 0; idx < allocated; ++idx) {
      if (pool_[Handle{idx}].depth + 1 >= stored_depth_) continue;
      for (int a = 0; a < engine_.num_actions() && !pool_exhausted_; ++a) {
        if (pool_.size() + static_cast<std::size_t>(p.obs_samples) > Profile::kMaxPoolNodes) {
          pool_exhausted_ = true;
          break;
        }
        for (int j = 0; j < p.obs_samples; ++j) {
          const Handle h = pool_.allocate();
          SEXTANT_CHECK(h.index == allocated);  // bump allocation after clear(): consecutive
          ++allocated;
          const TreeNode& u = pool_[Handle{idx}];
          TreeNode& c = pool_[h];
          c.key = child_key(u.key, static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(j));
          c.parent = Handle{idx};
          c.parent_action = static_cast<std::uint8_t>(a);
          c.child_index = static_cast<std::uint32_t>(j);
          c.depth = static_cast<std::uint8_t>(u.depth + 1);
          c.root_action = u.depth == 0 ? static_cast<std::uint8_t>(a) : u.root_action;
          c.beta_mask = initial_mask(c.key, c.depth);
          if (j == 0) pool_[Handle{idx}].children[a] = h;
        }
      }
    }
    stored_count_ = allocated;
    candidates_.reset(pool_, allocated, engine_.inv_c() * engine_.discount());
  }

  // The candidate scores of stored node idx, after its bounds or topology changed.
  void refresh_scores(std::uint32_t idx) {
    const TreeNode& n = pool_[Handle{idx}];
    unsigned switchable_actions = 0;
    for (int a = 0; a < engine_.num_actions(); ++a) {
      if (switchable(n, a)) switchable_actions |= 1u << a;
    }
    candidates_.rescore(idx, n, switchable_actions, engine_.num_actions());
  }

  // --- evaluation -----------------------------------------------------------

  static void node_values(const double* ub, const double* lb, int num_actions, bool informed, double& v_ub,
                          double& v_lb) {
    v_ub = -std::numeric_limits<double>::infinity();
    v_lb = informed ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    for (int a = 0; a < num_actions; ++a) {
      v_ub = ub[a] > v_ub ? ub[a] : v_ub;
      if (informed) {
        v_lb = lb[a] < v_lb ? lb[a] : v_lb;
      } else {
        v_lb = lb[a] > v_lb ? lb[a] : v_lb;
      }
    }
  }

  bool blind() const { return engine_.params().lb_rule == LbRule::blind; }

  // The blind lower bound of a simplified propagated node (u, a) reached by an
  // uninformed path: the best policy "act a, then repeat b whatever is
  // observed" (a POMDP policy: it never looks at the revealed states), worth
  // r + gamma * mean_j g_b(child j). Raises the certified lb (min below the
  // first simplified node) when it is higher; `sum_g[b]` = sum_j g_b(child j).
  double blind_frontier_lb(double lb, double r, const double* sum_g) const {
    const double scale = engine_.discount() * engine_.inv_c();
    for (int b = 0; b < engine_.num_actions(); ++b) {
      const double v = r + scale * sum_g[b];
      lb = v > lb ? v : lb;
    }
    return lb;
  }

  bool child_informed(bool informed_u, bool beta) const {
    return engine_.params().lb_rule == LbRule::paper ? !beta : (informed_u || !beta);
  }

  // The posterior at depth k < d, whose belief is in e's level k (e: the
  // planner's engine, or a worker's inside a task; `workers`: where the
  // children of its propagated nodes go, null inside a task).
  Bounds posterior(Engine& e, int k, std::uint64_t key, bool informed, Handle h, Workers* workers) {
    if (poll_deadline_ && e.check_deadline(k)) return {};
    e.prepare(k, key);
    double r[kA] = {}, ub[kA] = {}, lb[kA] = {}, g[kA] = {};
    e.rewards(k, r);
    const int num_actions = engine_.num_actions();
    std::uint64_t original = 0;
    for (int a = 0; a < num_actions; ++a) {
      const bool beta = h.valid() ? ((pool_[h].beta_mask >> a) & 1u) != 0 : initial_beta(key, a, k);
      const Bounds q = propagated(e, k, a, key, informed, h, beta, r[a], workers);
      ub[a] = q.ub;
      lb[a] = q.lb;
      g[a] = q.repeat;
      original += q.original;
      if (h.valid()) {
        TreeNode& n = pool_[h];
        n.r[a] = r[a];
        n.ub[a] = q.ub;
        n.lb[a] = q.lb;
        n.g[a] = q.repeat;
        n.original[a] = q.original;
      }
    }
    Bounds v;
    for (int a = 0; a < num_actions; ++a) v.g[a] = g[a];
    node_values(ub, lb, num_actions, informed, v.ub, v.lb);
    v.original = original;
    if (h.valid()) {
      TreeNode& n = pool_[h];
      n.informed = informed;
      n.v_ub = v.ub;
      n.v_lb = v.lb;
      // Inside a task the scores wait for the batch's end (refresh_subtree):
      // the candidates' blocks are shared by neighbouring nodes.
      if (&e == &engine_) refresh_scores(h.index);
    }
    return v;
  }

  // Q bounds of propagated node (u, a) at depth k; u's belief is in e's level k.
  Bounds propagated(Engine& e, int k, int a, std::uint64_t key_u, bool informed_u, Handle h_u, bool beta, double r,
                    Workers* workers) {
    const SparseParams& p = engine_.params();
    const double gamma = engine_.discount();
    const bool informed_children = child_informed(informed_u, beta);
    const bool with_g = blind();
    const int num_actions = engine_.num_actions();
    Bounds q;
    q.original = beta ? 1 : 0;
    if (beta) e.propagate_all(k, a);
    double sum_ub = 0.0, sum_lb = 0.0;
    double sum_g[kA] = {};  // blind: sum over the children of g_b(child)
    if (k == p.depth - 1) {
      if (beta) {
        if (e.state_only()) e.cache_prop_rewards(k);
        if (e.use_leaf_expectation()) {
          q.ub = q.lb = q.repeat = r + gamma * e.propagated_expected_reward(k);
          return q;
        }
      }
      if (!beta && engine_.state_only()) {  // the bulk of the tree: C rewards in one batch, max = min
        sum_ub = sum_lb = e.simplified_leaf_reward_sum(k, a);
        for (int b = 0; b < num_actions && with_g; ++b) sum_g[b] = sum_ub;
      } else {
        double per_action[kA] = {};
        for (int j = 0; j < p.obs_samples; ++j) {
          double* out = with_g ? per_action : nullptr;
          const LeafValue v = beta ? e.original_leaf(k, a, j, key_u, out) : e.simplified_leaf(k, a, j, out);
          sum_ub += v.max;
          sum_lb += informed_children ? v.min : v.max;
          for (int b = 0; b < num_actions && with_g; ++b) sum_g[b] += per_action[b];
        }
      }
    } else {
      const Handle first = h_u.valid() ? pool_[h_u].children[a] : Handle{};
      if (workers != nullptr) children_in_parallel(*workers, k, a, key_u, beta, informed_children, first);
      for (int j = 0; j < p.obs_samples; ++j) {
        const Handle child = first.valid() ? Handle{first.index + static_cast<std::uint32_t>(j)} : Handle{};
        const Bounds b = workers != nullptr ? workers->value(static_cast<std::size_t>(j))
                                            : child_bounds(e, k, a, j, key_u, beta, informed_children, child);
        sum_ub += b.ub;
        sum_lb += b.lb;
        for (int x = 0; x < num_actions && with_g; ++x) sum_g[x] += b.g[x];
        q.original += b.original;
      }
    }
    q.ub = r + gamma * (sum_ub * engine_.inv_c());
    q.lb = r + gamma * (sum_lb * engine_.inv_c());
    if (with_g) {
      q.repeat = r + gamma * (sum_g[a] * engine_.inv_c());
      if (!informed_u && !beta) q.lb = blind_frontier_lb(q.lb, r, sum_g);
    }
    return q;
  }

  // Child j of propagated node (u, a) at depth k (u's belief in e's level k):
  // built, then evaluated as a posterior.
  Bounds child_bounds(Engine& e, int k, int a, int j, std::uint64_t key_u, bool beta, bool informed, Handle child) {
    if (beta) {
      e.make_original_child(k, a, j, key_u);
    } else {
      e.make_simplified_child(k, a, j);
    }
    return posterior(e, k + 1, child_key(key_u, static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(j)), informed,
                     child, nullptr);
  }

  // The C children of (u, a) at depth k as tasks, child j into workers.value(j).
  // The planner's engine holds u prepared (and propagated by a when beta).
  // Their stored nodes get their scores here, after the batch.
  void children_in_parallel(Workers& workers, int k, int a, std::uint64_t key_u, bool beta, bool informed,
                            Handle first) {
    auto task = [&](typename Workers::Slot& slot, std::size_t j) {
      const Handle child = first.valid() ? Handle{first.index + static_cast<std::uint32_t>(j)} : Handle{};
      workers.value(j) = child_bounds(slot.engine, k, a, static_cast<int>(j), key_u, beta, informed, child);
    };
    const auto c = static_cast<std::size_t>(engine_.params().obs_samples);
    workers.run(engine_, k, c, task);
    if (!first.valid()) return;
    for (std::size_t j = 0; j < c; ++j) refresh_subtree(Handle{first.index + static_cast<std::uint32_t>(j)});
  }

  // The candidate scores of stored node h and of every stored node below it.
  void refresh_subtree(Handle h) {
    refresh_scores(h.index);
    const TreeNode& n = pool_[h];
    for (int a = 0; a < engine_.num_actions(); ++a) {
      const Handle first = n.children[a];
      if (!first.valid()) continue;
      for (int j = 0; j < engine_.params().obs_samples; ++j) {
        refresh_subtree(Handle{first.index + static_cast<std::uint32_t>(j)});
      }
    }
  }

  // --- refinement -----------------------------------------------------------

  int leader() const {
    const TreeNode& r = pool_[Handle{0}];
    int best = 0;
    for (int a = 1; a < engine_.num_actions(); ++a) {
      if (r.lb[a] > r.lb[best]) best = a;
    }
    return best;
  }

  bool separated() const {
    const TreeNode& r = pool_[Handle{0}];
    const int l = leader();
    for (int a = 0; a < engine_.num_actions(); ++a) {
      if (a != l && !(r.lb[l] > r.ub[a])) return false;
    }
    return true;
  }

  // Regenerates the particle sets along the path root -> h into the engine's levels.
  void regenerate_path(Handle h) {
    Handle path[Profile::kMaxDepth + 1];
    int length = 0;
    for (Handle c = h; c.valid(); c = pool_[c].parent) path[length++] = c;
    // path[length-1] is the root; walk down.
    for (int i = length - 1; i > 0; --i) {
      const TreeNode& u = pool_[path[i]];
      const TreeNode& c = pool_[path[i - 1]];
      const int k = u.depth;
      const int a = c.parent_action;
      engine_.prepare(k, u.key);
      if ((u.beta_mask >> a) & 1u) {
        engine_.propagate_all(k, a);
        engine_.make_original_child(k, a, static_cast<int>(c.child_index), u.key);
      } else {
        engine_.make_simplified_child(k, a, static_cast<int>(c.child_index));
      }
    }
  }

  // Switches (index, action) to original and walks the change up. False if
  // the deadline expired during the recomputation: nothing above the node is
  // updated then, so the root keeps the bounds of the last committed switch
  // (stored nodes inside the subtree may hold partial values, but the session
  // ends there and the next one rebuilds the tree).
  bool switch_to_original(std::uint32_t index, std::uint32_t action, Workers* workers) {
    const Handle h{index};
    const int a = static_cast<int>(action);
    TreeNode& n = pool_[h];
    const ActionMask old_mask = n.beta_mask;
    n.beta_mask = static_cast<ActionMask>(n.beta_mask | (1u << a));
    regenerate_path(h);
    engine_.prepare(n.depth, n.key);
    const Bounds q = propagated(engine_, n.depth, a, n.key, n.informed, h, true, n.r[a], workers);
    if (engine_.aborted()) {
      n.beta_mask = old_mask;
      return false;
    }
    const std::uint64_t old_original = n.original[a];
    n.ub[a] = q.ub;
    n.lb[a] = q.lb;
    n.g[a] = q.repeat;
    n.original[a] = q.original;
    const std::uint64_t added = q.original - old_original;
    total_original_ += added;

    const int num_actions = engine_.num_actions();
    const double gamma = engine_.discount();
    double v_ub = 0.0, v_lb = 0.0;
    node_values(n.ub, n.lb, num_actions, n.informed, v_ub, v_lb);
    bool changed = !(v_ub <= n.v_ub && v_ub >= n.v_ub) || !(v_lb <= n.v_lb && v_lb >= n.v_lb);
    n.v_ub = v_ub;
    n.v_lb = v_lb;
    refresh_scores(index);
    // Walk up; bounds stop changing at the first unchanged ancestor (the
    // paper's early stop; under the blind rule the repeat values change all
    // the way up), the original-node counts go all the way.
    const bool with_g = blind();
    for (Handle c = h; pool_[c].parent.valid();) {
      const Handle ph = pool_[c].parent;
      TreeNode& p = pool_[ph];
      const int pa = pool_[c].parent_action;
      p.original[pa] += added;
      if (changed || with_g) {
        double sum_ub = 0.0, sum_lb = 0.0, sum_g[kA] = {};
        const std::uint32_t first = p.children[pa].index;
        for (int j = 0; j < engine_.params().obs_samples; ++j) {
          const TreeNode& child = pool_[Handle{first + static_cast<std::uint32_t>(j)}];
          sum_ub += child.v_ub;
          sum_lb += child.v_lb;
          for (int b = 0; b < num_actions && with_g; ++b) sum_g[b] += child.g[b];
        }
        p.ub[pa] = p.r[pa] + gamma * (sum_ub * engine_.inv_c());
        p.lb[pa] = p.r[pa] + gamma * (sum_lb * engine_.inv_c());
        if (with_g) {
          p.g[pa] = p.r[pa] + gamma * (sum_g[pa] * engine_.inv_c());
          if (!p.informed && ((p.beta_mask >> pa) & 1u) == 0) p.lb[pa] = blind_frontier_lb(p.lb[pa], p.r[pa], sum_g);
        }
        node_values(p.ub, p.lb, num_actions, p.informed, v_ub, v_lb);
        changed = !(v_ub <= p.v_ub && v_ub >= p.v_ub) || !(v_lb <= p.v_lb && v_lb >= p.v_lb);
        p.v_ub = v_ub;
        p.v_lb = v_lb;
        refresh_scores(ph.index);
      }
      c = ph;
    }
    return true;
  }

  void record() {
    Record rec;
    const TreeNode& r = pool_[Handle{0}];
    for (int a = 0; a < engine_.num_actions(); ++a) {
      rec.ub[a] = r.ub[a];
      rec.lb[a] = r.lb[a];
    }
    rec.original_nodes = total_original_;
    (void)records_.push_back(rec);  // full only past kMaxIterations, where the loop stops
  }

  void notify(IterationObserver* observer, int iteration, std::size_t switched) const {
    if (observer == nullptr) return;
    const TreeNode& r = pool_[Handle{0}];
    const auto n = static_cast<std::size_t>(engine_.num_actions());
    observer->on_iteration({iteration, {r.ub, n}, {r.lb, n}, total_original_, switched});
  }

  SparseEngine<Model, Profile> engine_;
  Pool<TreeNode, Profile::kMaxPoolNodes> pool_;
  AdaptiveCandidates<Profile> candidates_;  // which nodes to switch next
  FixedVector<Record, static_cast<std::size_t>(Profile::kMaxIterations) + 1> records_;
  std::uint32_t stored_count_ = 0;
  int stored_depth_ = 1;
  int last_switchable_depth_ = 1;  // posteriors at this depth or deeper have no switchable node
  bool pool_exhausted_ = false;
  bool poll_deadline_ = false;
  std::uint64_t total_original_ = 0;
};

}  // namespace sextant::sparse
