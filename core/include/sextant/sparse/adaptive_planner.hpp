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
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "sextant/base/deadline.hpp"
#include "sextant/base/fixed_vector.hpp"
#include "sextant/base/pool.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_limits.hpp"
#include "sextant/sparse/sparse_engine.hpp"

namespace sextant::sparse {

template <model::GenerativeModel Model, typename Profile>
class AdaptiveSparsePlanner {
  static constexpr int kA = Profile::kMaxActions;
  static_assert(fits_sparse_engine<Profile>());  // beta_mask: kA <= 8 (profile_limits.hpp)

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
    std::uint8_t beta_mask = 0;  // bit a: propagated node (this, a) is original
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
    double g[kA] = {};  // lb rule blind: the value of repeating action a from this node
  };

  // One planning session from `root`. The deadline is read only during the
  // call, and must be a named object: a temporary deadline does not bind (the
  // overload without one runs to completion).
  template <std::size_t M>
  Result plan(const Model& model, const ParticleBelief<State, M>& root, const SparseParams& params,
              const Deadline& deadline, IterationObserver observer = {}) {
    const typename SparseEngine<Model, Profile>::Session session(engine_);
    Result result;
    records_.clear();
    if (!engine_.begin(model, params, deadline) || root.size() == 0 || params.switch_per_iteration < 1 ||
        params.max_iterations < 0 || params.stored_depth < 0 || params.initial_original_depth < 0 ||
        !(params.initial_original_fraction >= 0.0) ||
        !(params.initial_original_fraction <= 1.0)) {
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
    const Bounds root_bounds = posterior(0, kRootKey, false, Handle{0});
    poll_deadline_ = false;
    if (engine_.aborted()) {
      result.status = Status::deadline_reached;
      result.outcome = Outcome::deadline;
      result.bounds_valid = false;
      return result;
    }
    total_original_ = root_bounds.original;
    record();
    observer.notify(0);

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
      if (!collect_candidates()) {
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
      const std::size_t chosen = choose(iteration);
      // A switch recomputes a whole subtree (at d = 4 a depth-1 one holds
      // millions of nodes), so the deadline is also polled inside it.
      poll_deadline_ = true;
      std::size_t committed = 0;
      while (committed < chosen && switch_to_original(candidates_[committed].node, candidates_[committed].action)) {
        ++committed;
      }
      poll_deadline_ = false;
      if (committed > 0) {
        ++iteration;
        record();
        observer.notify(iteration);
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
              const Deadline&& deadline, IterationObserver observer = {}) = delete;

  // Root bounds of iteration 0, 1, ... of the last session.
  std::span<const Record> iterations() const { return records_.span(); }
  std::uint64_t weight_failures() const { return engine_.weight_failures(); }
  std::size_t pool_high_water() const { return pool_.high_water(); }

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
  struct Candidate {
    std::uint32_t node = 0;
    std::uint32_t action = 0;
    double score = 0.0;
    int depth = 0;
  };
  // gap's order: highest score, then shallowest, then first stored (a total
  // order, so the choice never depends on how the candidates were sorted).
  static bool ranks_before(const Candidate& c, const Candidate& b) {
    if (c.score > b.score) return true;
    if (c.score < b.score) return false;
    if (c.depth != b.depth) return c.depth < b.depth;
    return c.node != b.node ? c.node < b.node : c.action < b.action;
  }
  // Up to this many switches per iteration, gap keeps only the best
  // candidates during the scan (insertion into a short sorted list) instead
  // of listing every switchable node and sorting: the scan is then the whole
  // cost of choosing, which matters when the tree holds 10^4 stored nodes
  // (Experiment 2) and the planner runs 1000 iterations.
  // (A profile may set kTopKLimit: 0 makes gap list and sort every candidate,
  // the reference the tests compare the scan with.)
  static constexpr std::size_t kTopKLimit = [] {
    if constexpr (requires { Profile::kTopKLimit; }) {
      return static_cast<std::size_t>(Profile::kTopKLimit);
    } else {
      return std::size_t{32};
    }
  }();
  bool scan_keeps_best() const {
    return engine_.params().strategy == Strategy::gap &&
           static_cast<std::size_t>(engine_.params().switch_per_iteration) <= kTopKLimit;
  }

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

  std::uint8_t initial_mask(std::uint64_t key, int depth) const {
    std::uint8_t mask = 0;
    for (int a = 0; a < engine_.num_actions(); ++a) {
      if (initial_beta(key, a, depth)) mask = static_cast<std::uint8_t>(mask | (1u << a));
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
    rn.key = kRootKey;
    rn.beta_mask = initial_mask(kRootKey, 0);
    std::uint32_t allocated = 1;
    for (std::uint32_t idx = 0; idx < allocated; ++idx) {
      if (pool_[Handle{idx}].depth + 1 >= stored_depth_) continue;
      for (int a = 0; a < engine_.num_actions() && !pool_exhausted_; ++a) {
        if (pool_.size() + static_cast<std::size_t>(p.obs_samples) > Profile::kPoolNodes) {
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
    // No scores yet (iteration 0 computes them) in the blocks the tree uses.
    const std::size_t blocks = (allocated + kScoreBlockNodes - 1) / kScoreBlockNodes;
    std::fill(score_.begin(), score_.begin() + static_cast<std::ptrdiff_t>(blocks * kScoreBlockNodes * kA), kNotCandidate);
    std::fill(block_dirty_.begin(), block_dirty_.begin() + static_cast<std::ptrdiff_t>(blocks), true);
    // Stored breadth first, so each depth is one run of indices.
    level_start_.fill(allocated);
    for (std::uint32_t idx = allocated; idx-- > 0;) {
      const TreeNode& n = pool_[Handle{idx}];
      level_start_[n.depth] = idx;
      scan_root_action_[idx] = n.root_action;
    }
    const double weight_per_level = engine_.inv_c() * engine_.discount();
    double reach = 1.0;
    for (int k = 0; k <= Profile::kMaxDepth; ++k) {
      reach_[static_cast<std::size_t>(k)] = reach;
      reach *= weight_per_level;
    }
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

  // The posterior at depth k < d, whose belief is in the engine's level k.
  Bounds posterior(int k, std::uint64_t key, bool informed, Handle h) {
    if (poll_deadline_ && engine_.check_deadline(k)) return {};
    engine_.prepare(k, key);
    double r[kA] = {}, ub[kA] = {}, lb[kA] = {}, g[kA] = {};
    engine_.rewards(k, r);
    const int num_actions = engine_.num_actions();
    std::uint64_t original = 0;
    for (int a = 0; a < num_actions; ++a) {
      const bool beta = h.valid() ? ((pool_[h].beta_mask >> a) & 1u) != 0 : initial_beta(key, a, k);
      const Bounds q = propagated(k, a, key, informed, h, beta, r[a]);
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
      refresh_scores(h.index);
    }
    return v;
  }

  // Q bounds of propagated node (u, a) at depth k; u's belief is in level k.
  Bounds propagated(int k, int a, std::uint64_t key_u, bool informed_u, Handle h_u, bool beta, double r) {
    const SparseParams& p = engine_.params();
    const double gamma = engine_.discount();
    const bool informed_children = child_informed(informed_u, beta);
    const bool with_g = blind();
    const int num_actions = engine_.num_actions();
    Bounds q;
    q.original = beta ? 1 : 0;
    if (beta) engine_.propagate_all(k, a);
    double sum_ub = 0.0, sum_lb = 0.0;
    double sum_g[kA] = {};  // blind: sum over the children of g_b(child)
    if (k == p.depth - 1) {
      if (beta) {
        if (engine_.state_only()) engine_.cache_prop_rewards(k);
        if (engine_.use_leaf_expectation()) {
          q.ub = q.lb = q.repeat = r + gamma * engine_.propagated_expected_reward(k);
          return q;
        }
      }
      if (!beta && engine_.state_only()) {  // the bulk of the tree: C rewards in one batch, max = min
        sum_ub = sum_lb = engine_.simplified_leaf_reward_sum(k, a);
        for (int b = 0; b < num_actions && with_g; ++b) sum_g[b] = sum_ub;
      } else {
        double per_action[kA] = {};
        for (int j = 0; j < p.obs_samples; ++j) {
          double* out = with_g ? per_action : nullptr;
          const LeafValue v = beta ? engine_.original_leaf(k, a, j, key_u, out) : engine_.simplified_leaf(k, a, j, out);
          sum_ub += v.max;
          sum_lb += informed_children ? v.min : v.max;
          for (int b = 0; b < num_actions && with_g; ++b) sum_g[b] += per_action[b];
        }
      }
    } else {
      const Handle first = h_u.valid() ? pool_[h_u].children[a] : Handle{};
      for (int j = 0; j < p.obs_samples; ++j) {
        if (beta) {
          engine_.make_original_child(k, a, j, key_u);
        } else {
          engine_.make_simplified_child(k, a, j);
        }
        const Handle child = first.valid() ? Handle{first.index + static_cast<std::uint32_t>(j)} : Handle{};
        const Bounds b = posterior(k + 1, child_key(key_u, static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(j)),
                                   informed_children, child);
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

  // Fills candidates_ with the switchable stored nodes (gap: only in the
  // subtrees of the leader and of the actions overlapping it). False if none.
  bool collect_candidates() {
    candidates_.clear();
    const bool gap = engine_.params().strategy == Strategy::gap;
    const std::size_t wanted = static_cast<std::size_t>(engine_.params().switch_per_iteration);
    const bool top_k = scan_keeps_best();
    const TreeNode& root = pool_[Handle{0}];
    const int l = leader();
    bool in_play[kA] = {};
    for (int a = 0; a < engine_.num_actions(); ++a) in_play[a] = (a == l) || !(root.lb[l] > root.ub[a]);
    const int num_actions = engine_.num_actions();
    for (int pass = 0; pass < 2 && candidates_.empty(); ++pass) {
      const bool filter = gap && pass == 0;
      // Past the last switchable level there is nothing left to look at.
      for (int k = 0; k < last_switchable_depth_; ++k) {
        const std::uint32_t end = level_start_[static_cast<std::size_t>(k + 1)];
        for (std::uint32_t idx = level_start_[static_cast<std::size_t>(k)]; idx < end; ++idx) {
          // A block none of whose scores reaches the worst kept one holds
          // no candidate that ranks among the best: skip it.
          const std::uint32_t block = idx / kScoreBlockNodes;
          if (top_k && candidates_.size() == wanted && block_max(block) < candidates_[wanted - 1].score) {
            idx = (block + 1) * kScoreBlockNodes - 1;  // the loop's ++ moves to the next block
            continue;
          }
          const double* score = &score_[static_cast<std::size_t>(idx) * kA];
          for (int a = 0; a < num_actions; ++a) {
            if (score[a] < 0.0) continue;  // kNotCandidate: not switchable
            const int root_action = k == 0 ? a : scan_root_action_[idx];
            if (filter && !in_play[root_action]) continue;
            const Candidate c{idx, static_cast<std::uint32_t>(a), score[a], k};
            if (top_k) {
              keep_if_among_best(c, wanted);
            } else {
              SEXTANT_CHECK(candidates_.push_back(c));
            }
          }
        }
      }
      if (!gap) break;
    }
    return !candidates_.empty();
  }

  // The part of action a's interval [lb(a), ub(a)] inside its node's value
  // interval [v_lb, v_ub]. Were the bounds monotone under refinement (they
  // are in exact computation; the estimates are so only in expectation),
  // switching (u, a) could lower v_ub only if a attains it and raise a max
  // node's v_lb only above the current one, so this ranks the candidates (a
  // zero score still stays a candidate: every iteration switches something).
  // At an informed (min) node every action's lb counts and this is ub - lb.
  static double relevant_width(const TreeNode& n, int a) {
    const double top = n.ub[a] < n.v_ub ? n.ub[a] : n.v_ub;
    const double bottom = n.lb[a] > n.v_lb ? n.lb[a] : n.v_lb;
    return top > bottom ? top - bottom : 0.0;
  }

  // Recomputes the candidate scores of stored node idx after its bounds or
  // topology changed: relevant_width times (gamma / C)^depth, the weight of
  // the node's value in the root's.
  void refresh_scores(std::uint32_t idx) {
    const TreeNode& n = pool_[Handle{idx}];
    double* score = &score_[static_cast<std::size_t>(idx) * kA];
    for (int a = 0; a < engine_.num_actions(); ++a) {
      score[a] = switchable(n, a) ? reach_[n.depth] * relevant_width(n, a) : kNotCandidate;
    }
    block_dirty_[idx / kScoreBlockNodes] = true;
  }

  // The highest score in a block of kScoreBlockNodes nodes, recomputed when
  // one of them changed since. +infinity when one is NaN: a NaN score still
  // ranks by depth and index (ranks_before), so its block is never skipped.
  double block_max(std::uint32_t block) {
    if (block_dirty_[block]) {
      const std::size_t first = static_cast<std::size_t>(block) * kScoreBlockNodes * kA;
      double m = kNotCandidate;
      for (std::size_t i = first; i < first + kScoreBlockNodes * kA; ++i) {
        const double v = score_[i];
        if (std::isnan(v)) {
          m = std::numeric_limits<double>::infinity();
          break;
        }
        m = v > m ? v : m;
      }
      block_max_[block] = m;
      block_dirty_[block] = false;
    }
    return block_max_[block];
  }

  // Inserts c into candidates_ (sorted by ranks_before, at most `wanted` long) if it ranks among them.
  void keep_if_among_best(const Candidate& c, std::size_t wanted) {
    std::size_t size = candidates_.size();
    if (size == wanted) {
      if (!ranks_before(c, candidates_[size - 1])) return;
      candidates_.pop_back();
      --size;
    }
    SEXTANT_CHECK(candidates_.push_back(c));
    for (std::size_t i = size; i > 0 && ranks_before(candidates_[i], candidates_[i - 1]); --i) {
      const Candidate tmp = candidates_[i - 1];
      candidates_[i - 1] = candidates_[i];
      candidates_[i] = tmp;
    }
  }

  // Moves the nodes to switch this iteration to the front; returns how many.
  std::size_t choose(int iteration) {
    const std::size_t m = candidates_.size();
    const std::size_t k = static_cast<std::size_t>(engine_.params().switch_per_iteration) < m
                              ? static_cast<std::size_t>(engine_.params().switch_per_iteration)
                              : m;
    if (engine_.params().strategy == Strategy::random) {
      const RandomStream s(engine_.params().seed, child_key(kRootKey, static_cast<std::uint32_t>(iteration), 0),
                           Purpose::topology);
      for (std::size_t t = 0; t < k; ++t) {
        const std::size_t pick = t + s.below(static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(m - t));
        const Candidate tmp = candidates_[t];
        candidates_[t] = candidates_[pick];
        candidates_[pick] = tmp;
      }
    } else if (!scan_keeps_best()) {
      // The scan kept every candidate (a large switch count): sort the best k
      // to the front. Otherwise it kept only the best k, already in order.
      std::partial_sort(candidates_.begin(), candidates_.begin() + static_cast<std::ptrdiff_t>(k), candidates_.end(),
                        ranks_before);
    }
    return k;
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
  bool switch_to_original(std::uint32_t index, std::uint32_t action) {
    const Handle h{index};
    const int a = static_cast<int>(action);
    TreeNode& n = pool_[h];
    const std::uint8_t old_mask = n.beta_mask;
    n.beta_mask = static_cast<std::uint8_t>(n.beta_mask | (1u << a));
    regenerate_path(h);
    engine_.prepare(n.depth, n.key);
    const Bounds q = propagated(n.depth, a, n.key, n.informed, h, true, n.r[a]);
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

  SparseEngine<Model, Profile> engine_;
  Pool<TreeNode, Profile::kPoolNodes> pool_;
  FixedVector<Candidate, Profile::kPoolNodes * static_cast<std::size_t>(kA)> candidates_;
  // The candidate scores of every stored (node, action), kept up to date
  // wherever a node's bounds change (refresh_scores), so that the scan reads
  // 8 bytes per (node, action) in one array instead of two cache lines of
  // every node: in Experiment 2 it visits 10^4 stored nodes per iteration.
  // Blocks of nodes carry the maximum of their scores, so that once gap has
  // its k best the scan skips the blocks that cannot beat them.
  static constexpr double kNotCandidate = -1.0;  // scores are >= 0 otherwise
  static constexpr std::uint32_t kScoreBlockNodes = 16;
  static constexpr std::size_t kScoreBlocks = (Profile::kPoolNodes + kScoreBlockNodes - 1) / kScoreBlockNodes;
  std::array<double, kScoreBlocks * kScoreBlockNodes * static_cast<std::size_t>(kA)> score_{};
  std::array<double, kScoreBlocks> block_max_{};
  std::array<bool, kScoreBlocks> block_dirty_{};
  std::array<std::uint8_t, Profile::kPoolNodes> scan_root_action_{};
  std::array<std::uint32_t, Profile::kMaxDepth + 2> level_start_{};  // first stored index of each depth
  std::array<double, Profile::kMaxDepth + 1> reach_{};               // (gamma / C)^depth
  FixedVector<Record, static_cast<std::size_t>(Profile::kMaxIterations) + 1> records_;
  std::uint32_t stored_count_ = 0;
  int stored_depth_ = 1;
  int last_switchable_depth_ = 1;  // posteriors at this depth or deeper have no switchable node
  bool pool_exhausted_ = false;
  bool poll_deadline_ = false;
  std::uint64_t total_original_ = 0;
};

}  // namespace sextant::sparse
