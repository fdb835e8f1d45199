#pragma once
// The focused sparse planner (docs/algorithm.md section 10): best-first, on a
// tree grown lazily, with bounds on the FULL sparse planner's values on the
// same samples (full_planner.hpp), so that a certified action is the full
// planner's argmax for the same C, N, d and seed.
//
// The tree is the full planner's tree: the same node keys, so the same draws,
// and the engine's functions build every node the way the full planner does.
// A posterior, once opened, holds r(b_u, a) and an interval [lb, ub] on the
// full planner's Q_hat(u, a) for every action. A propagated node it has not
// expanded is valued by the cheap bounds of focused_bounds.hpp; expanding it
// builds its C children (or, at depth d - 1, bounds its C leaves within about
// 1e-12, mean_bounds.hpp, and evaluates them exactly if a trial comes back).
// The intervals of an expanded node are the full planner's own formula,
// r + gamma * ((sum_j V_j) * (1/C)), over its children's bounds in the same
// order: IEEE arithmetic is monotone in each operand, so the computed bounds
// bracket the computed value, and once every child is exact they equal it bit
// for bit.
//
// Each trial walks down from the root along the bound that decides it and
// expands the first unexpanded propagated node it meets; the bounds are then
// recomputed on the way back up. It either raises the leader's lb (highest
// lb; at a posterior only the action estimated best, at a propagated node the
// child with the most room to rise: root_choice() says why) or lowers its
// strongest rival's ub (highest other ub; at a posterior the action with the
// highest ub, at a propagated node the widest child). It stops when the
// leader's lb reaches every other action's ub (the full planner's argmax
// takes the first of equal values: lb = ub certifies against a later action
// only), when nothing is left to expand (the pool is full) or when the
// deadline passes (read before every trial, and between the children of a
// serial expansion; with workers a batch of children is the unit). Any stop
// returns an action (the leader when certified; below otherwise), its regret
// bound and whether it is certified: a deadline never leaves the robot
// without an action.
//
// Which action, when no action is certified: the leader's lower bound is
// sample-exact but, at a node not yet expanded, as loose as the worst
// particle, so a few trials into a session it favours whichever action was
// expanded first. Every node therefore also carries an estimate of the full
// planner's value (a blind policy's return at the nodes not expanded, the same
// r + gamma * mean backup above them, the exact value where bounds meet),
// and an uncertified session returns the action of the best estimate among
// those no other action's lower bound rules out. The estimate is reported as
// such and never enters the certificate.
//
// With workers (sparse/workers.hpp) an expansion's C children, or its C exact
// leaves, are the tasks of one batch: the pool nodes are allocated first, in
// the serial order, each task builds and bounds its own node (or writes its
// leaf's value to its own slot), and the leaves are summed in child order, so
// every number is the serial planner's.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "sextant/base/deadline.hpp"
#include "sextant/base/pool.hpp"
#include "sextant/base/same_value.hpp"
#include "sextant/sparse/focused_bounds.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/sparse_engine.hpp"
#include "sextant/sparse/workers.hpp"

namespace sextant::sparse {

// What a focused session did, beyond SparseResult.
struct FocusedStats {
  std::uint64_t trials = 0;
  std::uint64_t raising_trials = 0;      // of them: raising the leader's lower bound (pursued actions only)
  std::uint64_t expanded_nodes = 0;      // propagated nodes expanded
  std::uint64_t exact_leaf_nodes = 0;    // at depth d - 1: their C leaves evaluated exactly
  std::uint64_t bounded_leaf_nodes = 0;  // at depth d - 1: their C leaves bounded (mean_bounds.hpp)
  std::uint64_t opened_posteriors = 0;   // posteriors built and bounded (the root included)
};

template <model::GenerativeModel Model, typename Profile>
class FocusedSparsePlanner {
  using Engine = SparseEngine<Model, Profile>;
  static constexpr int kA = Profile::kMaxActions;
  // One bit per action: a byte for profiles of up to 8 actions (their node
  // size unchanged), 16 bits beyond (RockSample).
  using ActionMask = std::conditional_t<(kA <= 8), std::uint8_t, std::uint16_t>;

 public:
  using State = typename Model::State;
  using Result = SparseResult<kA>;
  static constexpr const char* kName = "focused";  // reports name the planner by this

  // The parallel workspace: one task per child of an expansion, its value
  // (a leaf's interval, one point when exact) in the task's slot.
  using Workers = SparseWorkers<Engine, MeanBounds, static_cast<std::size_t>(Profile::kMaxObsSamples)>;

  // One planning session from `root`; no heap. The deadline is read before
  // every trial and between the children of a serial expansion, and must be
  // a named object (a temporary does not bind).
  // With `workers` (attached to an executor) each expansion runs on its
  // workers; the result is the same.
  template <std::size_t M>
  Result plan(const Model& model, const ParticleBelief<State, M>& root, const SparseParams& params,
              const Deadline& deadline, Workers* workers = nullptr) {
    const typename Engine::Session session(engine_);
    const WorkersScope scope(*this, workers);
    Result result;
    stats_ = {};
    if (!engine_.begin(model, params, deadline) || root.size() == 0) {
      result.status = Status::invalid_argument;
      return result;
    }
    setup(model, params);
    engine_.set_root(root);
    root_ = pool_.allocate();
    pool_[root_].key = kSparseRootKey;
    engine_.prepare(0, kSparseRootKey);
    level_valid_[0] = true;
    level_key_[0] = kSparseRootKey;
    open(0, root_);

    result.num_actions = num_actions_;
    result.outcome = Outcome::pool_exhausted;
    result.status = Status::capacity_exceeded;
    while (true) {
      if (certified()) {
        result.outcome = exact_tie() ? Outcome::tie : Outcome::separated;
        result.status = Status::ok;
        break;
      }
      if (deadline.expired()) {
        result.outcome = Outcome::deadline;
        result.status = Status::deadline_reached;
        break;
      }
      if (!trial()) break;
    }
    fill(result, model, params);
    return result;
  }

  template <std::size_t M>
  Result plan(const Model& model, const ParticleBelief<State, M>& root, const SparseParams& params) {
    const NoDeadline none;
    return plan(model, root, params, none);
  }
  template <std::size_t M>
  Result plan(const Model& model, const ParticleBelief<State, M>& root, const SparseParams& params,
              const Deadline&& deadline, Workers* workers = nullptr) = delete;

  const FocusedStats& stats() const { return stats_; }
  std::uint64_t weight_failures() const { return engine_.weight_failures(); }

 private:
  // bounded: a node at depth d - 1 whose leaves are bounded, not yet exact
  // (expanding it again evaluates them exactly).
  enum class Prop : std::uint8_t { cheap, bounded, expanded, stuck };
  static bool expandable(Prop p) { return p == Prop::cheap || p == Prop::bounded; }
  using Extremes = PropagatedExtremes<kA>;
  static constexpr std::size_t kAllParticles = static_cast<std::size_t>(-1);  // future(): no witness

  struct Node {
    std::uint64_t key = 0;
    double r[kA] = {};
    double lb[kA] = {};
    double ub[kA] = {};
    double vlb = 0.0, vub = 0.0;  // max_a lb, max_a ub: the interval on V_hat(u)
    double rise = 0.0;            // >= vlb: how high vlb can rise along the pursued actions (a heuristic)
    double est[kA] = {};          // the estimate of Q_hat(u, a) (not a bound)
    double vest = 0.0;            // max_a est
    std::uint32_t first_child[kA] = {};
    Prop state[kA] = {};
    ActionMask open = 0;  // bit a: (u, a) has something left to expand under a non-empty interval
  };
  static_assert(kA <= 16, "Node::open holds one bit per action");

  // The workers of the current plan() call, forgotten when it returns.
  class [[nodiscard]] WorkersScope {
   public:
    WorkersScope(FocusedSparsePlanner& planner, Workers* workers) : planner_(&planner) {
      planner.workers_ = workers != nullptr && workers->attached() ? workers : nullptr;
    }
    ~WorkersScope() { planner_->workers_ = nullptr; }
    WorkersScope(const WorkersScope&) = delete;
    WorkersScope& operator=(const WorkersScope&) = delete;

   private:
    FocusedSparsePlanner* planner_;
  };

  void setup(const Model& model, const SparseParams& params) {
    pool_.clear();
    depth_ = params.depth;
    num_actions_ = engine_.num_actions();
    for (int k = 0; k <= Profile::kMaxDepth; ++k) {
      level_valid_[k] = false;
      prop_action_[k] = -1;
    }
    // Generic per-step bounds when the model has no reward_reach hook.
    const double g = model.discount();
    double sum = 0.0, power = 1.0;
    for (int t = 0; t <= Profile::kMaxDepth; ++t) {
      generic_future_[t] = sum * model.max_abs_reward();
      power *= g;
      sum += power;
    }
    // gamma^(t+1) times the ends of the terminal value's range, read once.
    if constexpr (model::HasTerminalValueRange<Model>) {
      const model::ValueRange range = model.terminal_value_range();
      power = 1.0;
      for (int t = 0; t <= Profile::kMaxDepth; ++t) {
        power *= g;
        terminal_future_.lo[t] = power * range.lo;
        terminal_future_.hi[t] = power * range.hi;
      }
    }
  }

  bool selectable(const Node& n) const { return n.open != 0 && n.vub > n.vlb; }

  // --- the root decision ---------------------------------------------------

  int leader() const {
    const Node& n = pool_[root_];
    int l = 0;
    for (int a = 1; a < num_actions_; ++a) l = n.lb[a] > n.lb[l] ? a : l;
    return l;
  }
  bool beats(int l, int a) const {
    const Node& n = pool_[root_];
    return n.lb[l] > n.ub[a] || (same_value(n.lb[l], n.ub[a]) && l < a);
  }
  bool certified() const {
    const int l = leader();
    for (int a = 0; a < num_actions_; ++a) {
      if (a != l && !beats(l, a)) return false;
    }
    return true;
  }
  bool exact_tie() const {
    const Node& n = pool_[root_];
    const int l = leader();
    for (int a = 0; a < num_actions_; ++a) {
      if (a != l && same_value(n.ub[a], n.lb[l])) return true;
    }
    return false;
  }

  // Which root action the next trial works on, and on which side. Only the
  // leader's lower bound and the other actions' upper bounds enter the
  // certificate, and they shrink differently: an upper bound on a
  // posterior's value (a max over actions) comes down only when every
  // action's does, while a lower bound rises as soon as one action's does.
  // So the leader is worked on from below (`raising`), along the actions its
  // posteriors are estimated best at (pursued()), when the room that leaves
  // it is at least the rival's gap; otherwise the rival, by widths. When the
  // leader has no such room left (an estimate chose an action that is not
  // the best), its trials go by widths too, so nothing that can still move
  // is left alone.
  int root_choice(bool& raising) const {
    const Node& n = pool_[root_];
    const int l = leader();
    int rival = -1;
    for (int a = 0; a < num_actions_; ++a) {
      if (a != l && !beats(l, a) && (rival < 0 || n.ub[a] > n.ub[rival])) rival = a;
    }
    const auto open = [&](int a) { return a >= 0 && ((n.open >> a) & 1u) != 0 && n.ub[a] > n.lb[a]; };
    const auto gap = [&](int a) { return n.ub[a] - n.lb[a]; };
    raising = false;
    if (open(l)) {
      const double room = raising_room(n, 0, l);
      if (room > 0.0 && (!open(rival) || room >= gap(rival))) {
        raising = true;
        return l;
      }
    }
    if (open(rival)) return rival;
    if (open(l)) return l;
    // Neither can move: any other action still in contention.
    int best = -1;
    for (int a = 0; a < num_actions_; ++a) {
      if (a != l && !beats(l, a) && open(a) && (best < 0 || n.ub[a] > n.ub[best])) best = a;
    }
    return best;
  }

  // The action whose lower bound a raising trial pursues at a posterior:
  // the best estimate, the highest upper bound among equal ones. A
  // heuristic: any choice leaves the bounds valid.
  int pursued(const Node& n) const {
    int best = 0;
    for (int a = 1; a < num_actions_; ++a) {
      if (n.est[a] > n.est[best] || (same_value(n.est[a], n.est[best]) && n.ub[a] > n.ub[best])) best = a;
    }
    return best;
  }
  // How far a posterior's lower bound can still rise along the pursued
  // actions of its subtree: Node::rise - vlb (0: not at all).
  static double raising_room(const Node& posterior) { return posterior.rise - posterior.vlb; }
  // The ceiling of (u, a)'s lower bound along the pursued actions below it:
  // the full planner's backup of its children's `rise`; an unexpanded node
  // (or one at depth d - 1) can rise to its upper bound.
  double rise_of(const Node& n, int k, int a) const {
    if (n.state[a] != Prop::expanded || k == depth_ - 1) return n.ub[a];
    const int c = engine_.params().obs_samples;
    double sum = 0.0;
    for (int j = 0; j < c; ++j) sum += pool_[Handle{n.first_child[a] + static_cast<std::uint32_t>(j)}].rise;
    return n.r[a] + engine_.discount() * (sum * engine_.inv_c());
  }
  double raising_room(const Node& n, int k, int a) const { return rise_of(n, k, a) - n.lb[a]; }
  // A raising trial's child of (u, a): the one with the most room; -1 when
  // none has any.
  int raising_child(const Node& n, int a) const {
    int best = -1;
    double most = 0.0;
    const int c = engine_.params().obs_samples;
    for (int j = 0; j < c; ++j) {
      const double room = raising_room(pool_[Handle{n.first_child[a] + static_cast<std::uint32_t>(j)}]);
      if (room > most) best = j, most = room;
    }
    return best;
  }

  int posterior_choice(const Node& n) const {
    int best = -1;
    for (int a = 0; a < num_actions_; ++a) {
      if (((n.open >> a) & 1u) == 0 || !(n.ub[a] > n.lb[a])) continue;
      if (best < 0 || n.ub[a] > n.ub[best] ||
          (same_value(n.ub[a], n.ub[best]) && n.ub[a] - n.lb[a] > n.ub[best] - n.lb[best]))
        best = a;
    }
    return best;
  }

  int child_choice(const Node& n, int a) const {
    int best = -1;
    double widest = 0.0;
    const int c = engine_.params().obs_samples;
    for (int j = 0; j < c; ++j) {
      const Node& child = pool_[Handle{n.first_child[a] + static_cast<std::uint32_t>(j)}];
      if (!selectable(child)) continue;
      const double w = child.vub - child.vlb;
      if (best < 0 || w > widest) best = j, widest = w;
    }
    return best;
  }

  // --- one trial -----------------------------------------------------------

  // Walks down and expands one propagated node; false when nothing at the
  // root can move any more.
  bool trial() {
    bool raising = false;
    int a = root_choice(raising);
    if (a < 0) return false;
    ++stats_.trials;
    if (raising) ++stats_.raising_trials;
    Handle u = root_;
    int k = 0;
    while (true) {
      path_node_[k] = u;
      path_action_[k] = a;
      Node& n = pool_[u];
      if (expandable(n.state[a])) {
        expand(k, u, a);
        break;
      }
      int j = raising ? raising_child(n, a) : -1;
      if (j < 0) {
        raising = false;  // no room below: on by widths, which always find a node to expand
        j = child_choice(n, a);
      }
      SEXTANT_CHECK(j >= 0);
      const Handle c{n.first_child[a] + static_cast<std::uint32_t>(j)};
      enter_child(k, a, j, n.key, pool_[c].key);
      u = c;
      ++k;
      a = raising ? pursued(pool_[u]) : posterior_choice(pool_[u]);
      SEXTANT_CHECK(a >= 0);
    }
    for (int m = k; m >= 0; --m) {
      recompute_prop(m, path_node_[m], path_action_[m]);
      recompute_posterior(pool_[path_node_[m]], m);
    }
    return true;
  }

  // --- the engine's levels, kept between trials ---------------------------

  void ensure_prop(int k, int a) {
    if (prop_action_[k] == a) return;
    engine_.propagate_all(k, a);
    if (k == depth_ - 1 && engine_.state_only()) engine_.cache_prop_rewards(k);
    prop_action_[k] = a;
  }

  // Level k + 1 := child j of (u, a), u at level k; prepared.
  void enter_child(int k, int a, int j, std::uint64_t key_u, std::uint64_t key_c) {
    if (level_valid_[k + 1] && level_key_[k + 1] == key_c) return;
    ensure_prop(k, a);
    engine_.make_original_child(k, a, j, key_u);
    engine_.prepare(k + 1, key_c);
    level_valid_[k + 1] = true;
    level_key_[k + 1] = key_c;
    prop_action_[k + 1] = -1;
    for (int m = k + 2; m <= depth_; ++m) level_valid_[m] = false;
  }

  // --- opening a posterior and expanding a propagated node ----------------

  // Level k holds node h's posterior, prepared (and no action propagated at
  // level k yet): its rewards and the cheap bound of every action.
  void open(int k, Handle h) {
    ++stats_.opened_posteriors;
    open_on(engine_, k, pool_[h]);
    prop_action_[k] = num_actions_ - 1;
  }

  // open() on engine e (the planner's, or a worker's); level k is left
  // propagated by the last action.
  void open_on(Engine& e, int k, Node& n) const {
    e.rewards(k, n.r);
    for (int a = 0; a < num_actions_; ++a) {
      e.propagate_all(k, a);
      if (k == depth_ - 1 && e.state_only()) e.cache_prop_rewards(k);
      n.state[a] = Prop::cheap;
      if (k == depth_ - 1 && e.use_leaf_expectation()) {
        // The full planner's value itself costs no more than a bound here.
        n.lb[a] = n.ub[a] = n.est[a] = n.r[a] + e.discount() * e.propagated_expected_reward(k);
        n.state[a] = Prop::expanded;
      } else if (k == depth_ - 1 && !e.state_only()) {
        // The estimate's leaf reads every R(x, b) and h(x) the bound needs: one pass.
        Extremes extremes;
        const double leaf = e.predictive_leaf_and_extremes(k, extremes).max;
        cheap_bound(e, k, n.r[a], n.lb[a], n.ub[a], &extremes);
        n.est[a] = within(n.r[a] + e.discount() * leaf, n.lb[a], n.ub[a]);
      } else {
        cheap_bound(e, k, n.r[a], n.lb[a], n.ub[a]);
        n.est[a] = within(estimate(e, k, n.key, a, n.r[a]), n.lb[a], n.ub[a]);
      }
    }
    recompute_posterior(n, k);
  }

  void expand(int k, Handle h, int a) {
    Node& n = pool_[h];
    if (k == depth_ - 1) {
      expand_leaves(k, n, a);
      return;
    }
    const int c = engine_.params().obs_samples;
    if (pool_.capacity() - pool_.size() < static_cast<std::size_t>(c)) {
      n.state[a] = Prop::stuck;
      return;
    }
    if (workers_ != nullptr) {
      if (!children_in_parallel(k, h, a)) return;
      n.state[a] = Prop::expanded;
      ++stats_.expanded_nodes;
      return;
    }
    for (int j = 0; j < c; ++j) {
      const Handle child = pool_.allocate();
      if (j == 0) n.first_child[a] = child.index;
      SEXTANT_CHECK(child.index == n.first_child[a] + static_cast<std::uint32_t>(j));  // never released: contiguous
      const std::uint64_t key = child_key(n.key, static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(j));
      pool_[child].key = key;
      enter_child(k, a, j, n.key, key);
      open(k + 1, child);
      if (j + 1 < c && engine_.deadline_expired()) {
        abandon(k, n, a, j + 1);
        return;
      }
    }
    n.state[a] = Prop::expanded;
    ++stats_.expanded_nodes;
  }

  // The C leaves of (k, a) at depth d - 1 (node n): first bounded, where the
  // engine can (a certificate rarely needs more: the bounds are within about
  // 1e-12 of the value), and evaluated exactly when a later trial comes back
  // for them. Either way the same formula as the full planner's, term by term
  // over the leaves' ends, so the interval holds its value. Exactly at once
  // when the cheap bound is already narrow (the particles' rewards nearly
  // equal): bounds could not narrow it much, and only the exact value shows
  // a tie, which such nodes are the likeliest to end in.
  void expand_leaves(int k, Node& n, int a) {
    ensure_prop(k, a);
    const bool narrow = n.ub[a] - n.lb[a] <= 1e-6 * (1.0 + std::fabs(n.lb[a]) + std::fabs(n.ub[a]));
    const bool bounds = n.state[a] == Prop::cheap && engine_.leaf_bounds_available() && !narrow;
    const int c = engine_.params().obs_samples;
    double lo = 0.0, hi = 0.0;
    if (workers_ != nullptr) {
      leaves_in_parallel(k, a, n.key, bounds);
      for (int j = 0; j < c; ++j) {
        lo += workers_->value(static_cast<std::size_t>(j)).lo;
        hi += workers_->value(static_cast<std::size_t>(j)).hi;
      }
    } else {
      for (int j = 0; j < c; ++j) {
        const MeanBounds leaf = leaf_value(engine_, k, a, j, n.key, bounds);
        lo += leaf.lo;
        hi += leaf.hi;
      }
    }
    const double g = engine_.discount(), inv_c = engine_.inv_c();
    if (n.state[a] == Prop::cheap) ++stats_.expanded_nodes;
    if (bounds) {
      n.lb[a] = n.r[a] + g * (lo * inv_c);
      n.ub[a] = n.r[a] + g * (hi * inv_c);
      n.est[a] = within(n.r[a] + g * ((0.5 * lo + 0.5 * hi) * inv_c), n.lb[a], n.ub[a]);
      n.state[a] = Prop::bounded;
      ++stats_.bounded_leaf_nodes;
    } else {
      n.lb[a] = n.ub[a] = n.est[a] = n.r[a] + g * (lo * inv_c);
      n.state[a] = Prop::expanded;
      ++stats_.exact_leaf_nodes;
    }
  }

  // Leaf j of (k, a): bounded, or exact as an interval of one point.
  static MeanBounds leaf_value(Engine& e, int k, int a, int j, std::uint64_t key_u, bool bounds) {
    if (bounds) return e.original_leaf_bounds(k, a, j, key_u);
    const double v = e.original_leaf(k, a, j, key_u).max;
    return {v, v};
  }

  // The deadline passed while (u, a)'s children were being opened (an
  // expansion near the root opens C posteriors, a millisecond or more): the
  // `opened` children are given back and (u, a) keeps its cheap bound, so
  // the session ends with the bounds and estimates it had before (serially,
  // on time). The session ends here, so no later allocation needs the
  // released slots.
  void abandon(int k, Node& n, int a, int opened) {
    for (int j = opened - 1; j >= 0; --j) pool_.release(Handle{n.first_child[a] + static_cast<std::uint32_t>(j)});
    stats_.opened_posteriors -= static_cast<std::uint64_t>(opened);
    for (int m = k + 1; m <= depth_; ++m) level_valid_[m] = false;
  }

  // --- an expansion's children as the tasks of one batch ------------------

  // The C leaves of (k, a), level k propagated by a, bounded or exact: leaf
  // j's in slot j.
  void leaves_in_parallel(int k, int a, std::uint64_t key_u, bool bounds) {
    Workers& w = *workers_;
    auto task = [&](typename Workers::Slot& slot, std::size_t t) {
      w.value(t) = leaf_value(slot.engine, k, a, static_cast<int>(t), key_u, bounds);
    };
    w.run(engine_, k, static_cast<std::size_t>(engine_.params().obs_samples), task);
  }

  // The C children of (u, a), u = node h at level k: their pool nodes in the
  // serial order, then each built and opened by a task on a worker's copy of
  // level k. The last child's task leaves its level k + 1 in the planner's
  // engine, which then holds what the serial loop leaves there (the same
  // posterior, propagated by the same action), so the next trial starts from
  // the same levels. Then the deadline is read as the serial loop reads it
  // between children, and the batch is given back as the serial loop gives
  // back its part: false when the deadline passed (the same result, and the
  // same reads of the deadline, on any number of workers).
  bool children_in_parallel(int k, Handle h, int a) {
    Node& n = pool_[h];
    const int c = engine_.params().obs_samples;
    for (int j = 0; j < c; ++j) {
      const Handle child = pool_.allocate();
      if (j == 0) n.first_child[a] = child.index;
      SEXTANT_CHECK(child.index == n.first_child[a] + static_cast<std::uint32_t>(j));  // never released: contiguous
      pool_[child].key = child_key(n.key, static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(j));
    }
    ensure_prop(k, a);  // the level the workers copy
    const std::uint64_t key_u = n.key;
    const std::uint32_t first = n.first_child[a];
    auto task = [&](typename Workers::Slot& slot, std::size_t t) {
      Engine& e = slot.engine;
      Node& child = pool_[Handle{first + static_cast<std::uint32_t>(t)}];
      e.make_original_child(k, a, static_cast<int>(t), key_u);
      e.prepare(k + 1, child.key);
      open_on(e, k + 1, child);
      if (t + 1 == static_cast<std::size_t>(c)) engine_.level(k + 1) = e.level(k + 1);
    };
    workers_->run(engine_, k, static_cast<std::size_t>(c), task);
    stats_.opened_posteriors += static_cast<std::uint64_t>(c);
    level_valid_[k + 1] = true;
    level_key_[k + 1] = pool_[Handle{first + static_cast<std::uint32_t>(c - 1)}].key;
    prop_action_[k + 1] = num_actions_ - 1;
    for (int m = k + 2; m <= depth_; ++m) level_valid_[m] = false;
    for (int j = 0; j + 1 < c; ++j) {
      if (engine_.deadline_expired()) {
        abandon(k, n, a, c);
        return false;
      }
    }
    return true;
  }

  // [lb, ub] on the full planner's Q_hat(u, a) from (u, a)'s propagated
  // particles (level k, propagated by a): focused_bounds.hpp.
  // `known`: the propagated particles' reward and terminal extremes, already
  // gathered (the deepest level, rewards that depend on the action).
  void cheap_bound(Engine& e, int k, double r, double& lb, double& ub, const Extremes* known = nullptr) const {
    const auto& l = e.level(k);
    const Model& m = e.model();
    const std::size_t n = l.prop_size;
    const double g = e.discount();
    double hi = -std::numeric_limits<double>::infinity();
    double lo = -std::numeric_limits<double>::infinity();  // max over blind actions of the least value
    if (k == depth_ - 1 && e.state_only()) {
      // prop_reward holds R(x) + gamma h(x): exactly what a leaf averages.
      double least = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < n; ++i) {
        hi = l.prop_reward[i] > hi ? l.prop_reward[i] : hi;
        least = l.prop_reward[i] < least ? l.prop_reward[i] : least;
      }
      lo = least;
    } else {
      const int steps = depth_ - 1 - k;  // reward steps below the child (0 at the leaves)
      // A state-only reward is every blind action's: its extremes are found once.
      const double* shared = e.state_only() ? e.propagated_state_rewards(k) : nullptr;
      // The least next reward under each blind action, and a witness: the
      // particle of the first least reward, the likeliest to be least further
      // down too.
      double shared_least = std::numeric_limits<double>::infinity();
      std::size_t witness = 0;
      if (shared != nullptr) {
        for (std::size_t i = 0; i < n; ++i) {
          hi = shared[i] > hi ? shared[i] : hi;
          if (shared[i] < shared_least) shared_least = shared[i], witness = i;
        }
      }
      double least[kA] = {};
      if (known != nullptr) hi = known->greatest;
      for (int b = 0; b < num_actions_; ++b) {
        least[b] = known != nullptr ? known->least[b] : shared_least;
        for (std::size_t i = 0; shared == nullptr && known == nullptr && i < n; ++i) {
          const double v = m.reward(l.prop[i], b);
          hi = v > hi ? v : hi;
          if (v < least[b]) {
            least[b] = v;
            if (b == 0) witness = i;
          }
        }
      }
      lo = best_blind_floor(e, k, steps, least, witness);
      hi += future(e, k, 0, steps, true);
      if constexpr (model::HasTerminalValue<Model>) {
        if (steps == 0) {
          double hmax = -std::numeric_limits<double>::infinity(), hmin = std::numeric_limits<double>::infinity();
          if (known != nullptr) hmax = known->h_greatest, hmin = known->h_least;
          for (std::size_t i = 0; known == nullptr && i < n; ++i) {
            const double h = m.terminal_value(l.prop[i]);
            hmax = h > hmax ? h : hmax;
            hmin = h < hmin ? h : hmin;
          }
          hi += g * hmax;
          lo += g * hmin;
        }
      }
      if constexpr (model::HasLeafPolicies<Model>) {
        if (steps == 0) leaf_option_bounds(e, k, hi, lo);
      }
    }
    const double scale = 1.0 + std::fabs(r) + std::fabs(g * hi) + std::fabs(g * lo);
    ub = r + g * hi;
    lb = r + g * lo;
    if (std::isfinite(ub)) ub += 1e-9 * scale;
    if (std::isfinite(lb)) lb -= 1e-9 * scale;
  }

  // max over blind actions b of least[b] + future(e, k, b, steps, false):
  // the lower bound's part below the next reward. A blind action's future
  // from the witness particle alone is at least its future from them all (a
  // least over fewer states, summed by the same monotone operations), so the
  // actions are taken in decreasing order of that cheap ceiling, and those
  // whose ceiling cannot beat the best value so far are skipped: the same
  // maximum, with most of the reach bounds over all particles left out.
  double best_blind_floor(Engine& e, int k, int steps, const double* least, std::size_t witness) const {
    double lo = -std::numeric_limits<double>::infinity();
    const std::size_t n = e.level(k).prop_size;
    if (steps == 0 || n <= 1 || !HasRewardReach<Model>) {
      // Every value is cheap here: a plain max, without the ordering's |A|^2
      // comparisons (5% of RockSample's focused step when they ran here too).
      for (int b = 0; b < num_actions_; ++b) {
        const double v = least[b] + future(e, k, b, steps, false);
        lo = v > lo ? v : lo;
      }
      return lo;
    }
    double ceiling[kA];
    for (int b = 0; b < num_actions_; ++b) ceiling[b] = least[b] + future(e, k, b, steps, false, witness);
    return greatest_under_ceilings(num_actions_, ceiling,
                                   [&](int b) { return least[b] + future(e, k, b, steps, false); });
  }

  // The estimate of Q_hat(u, a) at an unexpanded (u, a), u = node `key` at
  // level k propagated by a: the rewards the tree counts below its children,
  // by the best blind policy (SparseEngine::best_blind_return), and at the
  // deepest level the leaf itself under the propagated particles' prior
  // weights, which a leaf's max makes no more, in expectation, than the mean
  // of the leaves below. Both err low against expanded nodes, the side a
  // cautious choice forgives.
  double estimate(Engine& e, int k, std::uint64_t key, int a, double r) const {
    const int steps = depth_ - 1 - k;
    const double v = steps == 0 ? e.predictive_leaf(k).max
                                : e.best_blind_return(k, steps, child_key(key, static_cast<std::uint32_t>(a), 0));
    return r + e.discount() * v;
  }

  // An estimate is of a value known to lie in [lb, ub]: clamped there, it is
  // the value itself once the interval closes.
  static double within(double v, double lb, double ub) { return v < lb ? lb : (v > ub ? ub : v); }

  // The leaf's options beyond its last action (model/knowledge.hpp), for the
  // children of (k, .) at the deepest level. A frontier policy's option is a
  // weighted mean of L_q over the leaf's particles, all of them propagated
  // particles of level k, so it lies between their least and greatest L_q.
  // A family's option, its best member's mean, is at most the mean of each
  // particle's own best member (the hook's value for that state alone), so
  // at most the greatest of those, and at least the family's floor. The leaf
  // is the max over its options, so each can only raise both ends of the
  // interval on the last action's part [lo, hi].
  void leaf_option_bounds(Engine& e, int k, double& hi, double& lo) const {
    const auto& l = e.level(k);
    const Model& m = e.model();
    if constexpr (model::HasFrontierPolicies<Model>) {
      // The engine's cache of L_q, which the exact leaves of this node read too.
      const int count = m.frontier_policy_count();
      std::array<double, model::kMaxFrontierPolicies> most{}, least{};
      most.fill(-std::numeric_limits<double>::infinity());
      least.fill(std::numeric_limits<double>::infinity());
      for (std::size_t i = 0; i < l.prop_size; ++i) {
        const double* values = e.propagated_policy_values(k, i);
        for (int q = 0; q < count; ++q) {
          const auto qq = static_cast<std::size_t>(q);
          most[qq] = values[q] > most[qq] ? values[q] : most[qq];
          least[qq] = values[q] < least[qq] ? values[q] : least[qq];
        }
      }
      for (int q = 0; q < count; ++q) {
        const auto qq = static_cast<std::size_t>(q);
        hi = most[qq] > hi ? most[qq] : hi;
        lo = least[qq] > lo ? least[qq] : lo;
      }
    }
    if constexpr (model::HasFrontierFamily<Model>) {
      constexpr double kOne = 1.0;
      double most = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < l.prop_size; ++i) {
        double v = 0.0;
        if constexpr (model::HasFrontierFamilyBound<Model>) {
          v = m.frontier_family_bound(l.prop[i]);  // cheaper, and at least the family's value there
        } else {
          v = m.frontier_family_value(&l.prop[i], &kOne, 1, 1.0);
        }
        most = v > most ? v : most;
      }
      const double floor = m.frontier_family_floor();
      hi = most > hi ? most : hi;
      lo = floor > lo ? floor : lo;
    }
  }

  // Bound on sum_{t=1..steps} gamma^t R_t below a child of (k, .), from the
  // propagated particles of level k: per step, the extreme over the particles
  // of the model's reward_reach, or max_abs_reward without the hook; then a
  // terminal value's gamma^(steps+1) h at the leaves, bounded by the model's
  // terminal_value_range (without that hook h is unbounded, and so is this);
  // leaf options make it unbounded above (no hook bounds a policy's value
  // from a state reached later; below, the leaf is at least its last
  // action's part). With a `witness`, from that particle of level k alone.
  double future(Engine& e, int k, int blind, int steps, bool upper, std::size_t witness = kAllParticles) const {
    if (steps == 0) return 0.0;
    if constexpr (model::HasTerminalValue<Model> && !model::HasTerminalValueRange<Model>) {
      return upper ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    }
    if constexpr (model::HasLeafPolicies<Model>) {
      if (upper) return std::numeric_limits<double>::infinity();
    }
    return rewards_below(e, k, blind, steps, upper, witness) + terminal_below(steps, upper);
  }

  // gamma^(steps+1) times the end of the terminal value's range that bounds
  // h at the leaves `steps` reward steps below a child; 0 without h.
  double terminal_below(int steps, bool upper) const {
    if constexpr (model::HasTerminalValueRange<Model>) {
      return upper ? terminal_future_.hi[steps] : terminal_future_.lo[steps];
    } else {
      (void)steps, (void)upper;
      return 0.0;
    }
  }

  // The rewards' part of future().
  double rewards_below(Engine& e, int k, int blind, int steps, bool upper, std::size_t witness) const {
    if constexpr (HasRewardReach<Model>) {
      const auto& l = e.level(k);
      const Model& m = e.model();
      const State* xs = witness == kAllParticles ? l.prop.data() : l.prop.data() + witness;
      const std::size_t n = witness == kAllParticles ? l.prop_size : 1;
      double sum = 0.0, power = 1.0;
      for (int t = 1; t <= steps; ++t) {
        power *= e.discount();
        double ext = upper ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
        if constexpr (HasRewardReachExtremes<Model>) {
          if (n > 0) {
            ext = upper ? m.reward_reach_greatest_hi(xs, n, t) : m.reward_reach_least_lo(xs, n, t, blind);
          }
        } else {
          for (std::size_t i = 0; i < n; ++i) {
            const RewardReach rr = m.reward_reach(xs[i], t, blind);
            ext = upper ? (rr.hi > ext ? rr.hi : ext) : (rr.lo < ext ? rr.lo : ext);
          }
        }
        sum += power * ext;
      }
      return sum;
    } else {
      (void)e, (void)k, (void)blind, (void)witness;
      return upper ? generic_future_[steps] : -generic_future_[steps];
    }
  }

  // --- the bounds on the way up -------------------------------------------

  void recompute_prop(int k, Handle h, int a) {
    Node& n = pool_[h];
    if (n.state[a] != Prop::expanded || k == depth_ - 1) return;
    double su = 0.0, sl = 0.0, se = 0.0;
    bool any_open = false;
    const int c = engine_.params().obs_samples;
    for (int j = 0; j < c; ++j) {
      const Node& child = pool_[Handle{n.first_child[a] + static_cast<std::uint32_t>(j)}];
      su += child.vub;
      sl += child.vlb;
      se += child.vest;
      any_open = any_open || selectable(child);
    }
    n.ub[a] = n.r[a] + engine_.discount() * (su * engine_.inv_c());
    n.lb[a] = n.r[a] + engine_.discount() * (sl * engine_.inv_c());
    n.est[a] = within(n.r[a] + engine_.discount() * (se * engine_.inv_c()), n.lb[a], n.ub[a]);
    n.state[a] = Prop::expanded;
    if (any_open) {
      n.open = static_cast<ActionMask>(n.open | (1u << a));
    } else {
      n.open = static_cast<ActionMask>(n.open & ~(1u << a));
    }
  }

  void recompute_posterior(Node& n, int k) const {
    n.vub = -std::numeric_limits<double>::infinity();
    n.vlb = -std::numeric_limits<double>::infinity();
    n.vest = -std::numeric_limits<double>::infinity();
    for (int a = 0; a < num_actions_; ++a) {
      n.vub = n.ub[a] > n.vub ? n.ub[a] : n.vub;
      n.vlb = n.lb[a] > n.vlb ? n.lb[a] : n.vlb;
      n.vest = n.est[a] > n.vest ? n.est[a] : n.vest;
      if (expandable(n.state[a])) n.open = static_cast<ActionMask>(n.open | (1u << a));
      if (n.state[a] == Prop::stuck || (n.state[a] == Prop::expanded && same_value(n.ub[a], n.lb[a])))
        n.open = static_cast<ActionMask>(n.open & ~(1u << a));
    }
    const int p = pursued(n);
    const double ceiling = ((n.open >> p) & 1u) != 0 ? rise_of(n, k, p) : n.lb[p];
    n.rise = ceiling > n.vlb ? ceiling : n.vlb;
  }

  // The action a session returns: the leader when certified; otherwise the
  // best estimate among the actions whose upper bound reaches every lower
  // bound (an action another provably beats is never chosen), the first of
  // equal estimates.
  int choice() const {
    const int l = leader();
    if (certified()) return l;
    const Node& n = pool_[root_];
    int best = l;
    for (int a = 0; a < num_actions_; ++a) {
      if (a == l || beats(l, a)) continue;
      if (n.est[a] > n.est[best] || (same_value(n.est[a], n.est[best]) && a < best)) best = a;
    }
    return best;
  }

  void fill(Result& result, const Model& model, const SparseParams& params) const {
    const Node& n = pool_[root_];
    const int l = choice();
    result.action = l;
    result.certified = certified();
    double rival = -std::numeric_limits<double>::infinity();
    for (int a = 0; a < num_actions_; ++a) {
      result.ub[a] = n.ub[a];
      result.lb[a] = n.lb[a];
      result.q[a] = n.est[a];
      if (a != l && n.ub[a] > rival) rival = n.ub[a];
    }
    result.regret_bound = num_actions_ > 1 ? rival - n.lb[l] : 0.0;
    result.iterations = static_cast<int>(stats_.trials);
    result.total_nodes = count_propagated_nodes(params.depth, params.obs_samples, num_actions_);
    result.original_nodes = stats_.expanded_nodes;
    result.stored_nodes = pool_.size();
    result.pool_exhausted = result.outcome == Outcome::pool_exhausted;
    result.guarantee = theorem3_guarantee(params.depth, params.obs_samples, num_actions_, model.max_abs_reward(),
                                          model.discount(), params.guarantee_confidence);
  }

  Engine engine_;
  Pool<Node, Profile::kMaxPoolNodes> pool_;
  Handle root_{};
  int depth_ = 1;
  int num_actions_ = 1;
  FocusedStats stats_{};
  double generic_future_[Profile::kMaxDepth + 1] = {};
  // gamma^(t+1) lo and gamma^(t+1) hi of terminal_value_range, for models
  // with the hook (no storage for the others).
  struct TerminalFuture {
    double lo[Profile::kMaxDepth + 1] = {};
    double hi[Profile::kMaxDepth + 1] = {};
  };
  struct NoTerminalFuture {};
  [[no_unique_address]] std::conditional_t<model::HasTerminalValueRange<Model>, TerminalFuture, NoTerminalFuture>
      terminal_future_{};
  bool level_valid_[Profile::kMaxDepth + 1] = {};
  std::uint64_t level_key_[Profile::kMaxDepth + 1] = {};
  int prop_action_[Profile::kMaxDepth + 1] = {};
  Handle path_node_[Profile::kMaxDepth + 1] = {};
  int path_action_[Profile::kMaxDepth + 1] = {};
  Workers* workers_ = nullptr;  // non-null during a plan() call with attached workers
};

}  // namespace sextant::sparse
