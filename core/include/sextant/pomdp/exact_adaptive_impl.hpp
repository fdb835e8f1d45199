#pragma once
// Implementation of AdaptiveExactPlanner (included by exact_adaptive.hpp).
#include <limits>

#include "sextant/base/same_value.hpp"

namespace sextant::exact {

namespace detail {
inline std::uint64_t propagated_key(std::uint64_t posterior_key, int action) {
  return child_key(posterior_key, static_cast<std::uint32_t>(action), 0xFFFFFFFFu);
}
inline std::uint64_t posterior_key(std::uint64_t propagated_key_value, bool delta, int label) {
  return child_key(propagated_key_value, delta ? 1u : 0u, static_cast<std::uint32_t>(label));
}
}  // namespace detail

template <class Profile>
AdaptiveResult AdaptiveExactPlanner<Profile>::plan_from(const TabularPomdp& model, const AdaptiveOptions& options,
                                                        const TopologyInit& init, const Deadline& deadline,
                                                        IterationObserver* observer, Workers* workers) {
  if (!fits(model, options)) return invalid_result();
  if (workers != nullptr && !workers_fit(*workers, model, options)) return invalid_result();
  model_ = &model;
  num_states_ = model.num_states;
  num_actions_ = model.num_actions;
  depth_ = options.depth;
  gamma_ = model.discount;
  lb_rule_ = options.lb_rule;
  seed_ = options.seed;
  strategy_ = options.strategy;
  candidate_count_ = 0;
  discount_powers_[0] = 1.0;
  for (int t = 1; t <= kMaxDepth; ++t) discount_powers_[t] = discount_powers_[t - 1] * model.discount;
  // Pruning dominated actions is right for deciding; refining to tau_Z
  // (stop_when_certified = false) must reach every subtree.
  prune_dominated_ = options.stop_when_certified;
  stored_depth_ = options.stored_depth < 0 ? (depth_ > 0 ? depth_ - 1 : 0)
                                           : (options.stored_depth > depth_ ? depth_ : options.stored_depth);
  posteriors_.clear();
  propagated_.clear();
  original_nodes_ = 0;
  capacity_limited_ = false;

  build_value_tables();
  root_ = posteriors_.allocate();
  {
    PosteriorNode& root = posteriors_[root_];
    root.key = kExactRootKey;
    root.reach = 1.0;
  }
  std::span<double> b0 = belief_at(0);
  for (int x = 0; x < num_states_; ++x)
    b0[static_cast<std::size_t>(x)] = model.initial_belief[static_cast<std::size_t>(x)];

  if (depth_ == 0) {
    // The root is the last decision: Q(b0, a) = r(b0, a), nothing to refine.
    for (int a = 0; a < num_actions_; ++a) root_ub_[a] = root_lb_[a] = expected_reward(model, b0, a);
  } else {
    bool any_original = false;
    if (!expand_posterior(root_, init, any_original)) capacity_limited_ = true;
    read_root();
    push_candidates_below(root_);
  }
  if (observer != nullptr) observer->on_iteration({0, root_ub(), root_lb(), original_nodes_, 0});

  AdaptiveResult result;
  Candidate chosen[Profile::kMaxSwitchPerIteration];
  const auto k = static_cast<std::size_t>(options.switch_per_iteration);
  int iteration = 0;
  for (;;) {
    const bool is_separated = separated(leader());
    if (is_separated && options.stop_when_certified) {
      result.outcome = Outcome::separated;
      break;
    }
    if (depth_ == 0) {
      result.outcome = is_separated ? Outcome::separated : Outcome::tie;
      break;
    }
    if (iteration >= options.max_iterations) {
      result.outcome = Outcome::iteration_budget;
      break;
    }
    if (deadline.expired()) {
      result.outcome = Outcome::deadline;
      break;
    }
    const std::size_t n =
        options.strategy == Strategy::gap ? select_gap(chosen, k) : select_random(chosen, k, iteration);
    if (n == 0) {
      // No simplified node left that could move a bound: the bounds are exact.
      result.outcome = is_separated ? Outcome::separated : Outcome::tie;
      break;
    }
    std::size_t switched = 0;
    if (workers != nullptr) {
      switched = switch_in_parallel(chosen, n, *workers);
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        if (switch_to_original(Handle{chosen[i].prop})) {
          ++switched;
        } else {
          push_candidate(Handle{chosen[i].prop});  // still simplified: keep it for later
        }
      }
    }
    if (switched == 0) {
      result.outcome = Outcome::pool_exhausted;
      break;
    }
    ++iteration;
    if (observer != nullptr) observer->on_iteration({iteration, root_ub(), root_lb(), original_nodes_, switched});
  }
  result.iterations = iteration;
  fill_result(result);
  return result;
}

template <class Profile>
void AdaptiveExactPlanner<Profile>::build_value_tables() {
  const TabularPomdp& m = *model_;
  for (int t = depth_; t >= 1; --t) {
    double* vmax = v_max_ + static_cast<std::size_t>(t) * kMaxStates;
    double* vmin = v_min_ + static_cast<std::size_t>(t) * kMaxStates;
    const double* next_max = v_max_ + static_cast<std::size_t>(t + 1) * kMaxStates;
    const double* next_min = v_min_ + static_cast<std::size_t>(t + 1) * kMaxStates;
    for (int x = 0; x < num_states_; ++x) {
      double best = -std::numeric_limits<double>::infinity();
      double worst = std::numeric_limits<double>::infinity();
      for (int a = 0; a < num_actions_; ++a) {
        double future_max = 0.0, future_min = 0.0;
        if (t < depth_) {
          const std::span<const double> row = m.transition_row(a, x);
          for (int y = 0; y < num_states_; ++y) {
            future_max += row[static_cast<std::size_t>(y)] * next_max[y];
            future_min += row[static_cast<std::size_t>(y)] * next_min[y];
          }
        }
        const double q_max = m.R(x, a) + gamma_ * future_max;
        const double q_min = m.R(x, a) + gamma_ * future_min;
        if (q_max > best) best = q_max;
        if (q_min < worst) worst = q_min;
      }
      vmax[x] = best;
      vmin[x] = worst;
    }
  }
  if (lb_rule_ != LbRule::blind) return;
  // W_a(t, x): the value of repeating action a from state x at depth t.
  for (int a = 0; a < num_actions_; ++a) {
    for (int t = depth_; t >= 1; --t) {
      double* w = v_fixed_ + (static_cast<std::size_t>(a) * (kMaxDepth + 1) + static_cast<std::size_t>(t)) * kMaxStates;
      const double* next = w + kMaxStates;
      for (int x = 0; x < num_states_; ++x) {
        double future = 0.0;
        if (t < depth_) {
          const std::span<const double> row = m.transition_row(a, x);
          for (int y = 0; y < num_states_; ++y) future += row[static_cast<std::size_t>(y)] * next[y];
        }
        w[x] = m.R(x, a) + gamma_ * future;
      }
    }
  }
}

template <class Profile>
void AdaptiveExactPlanner<Profile>::regenerate_into(Handle u, const Levels& s) const {
  // Collect the path root -> u, then replay it forwards.
  int n = 0;
  for (Handle h = u; h.valid();) {
    s.path[n++] = h;
    const PosteriorNode& node = posteriors_[h];
    h = node.parent.valid() ? propagated_[node.parent].parent : Handle{};
  }
  const TabularPomdp& m = *model_;
  std::span<double> b0 = level(s.beliefs, 0);
  for (int x = 0; x < num_states_; ++x) b0[static_cast<std::size_t>(x)] = m.initial_belief[static_cast<std::size_t>(x)];
  for (int i = n - 2; i >= 0; --i) {
    const PosteriorNode& child = posteriors_[s.path[i]];
    const int t = child.depth - 1;
    std::span<double> next = level(s.beliefs, child.depth);
    if (child.delta) {
      set_delta(next, child.label);
      continue;
    }
    const int a = propagated_[child.parent].action;
    predict(m, a, level(s.beliefs, t), level(s.predicted, t));
    const double pz = observation_joint(m, a, child.label, level(s.predicted, t), next);
    const double inv = 1.0 / pz;
    for (double& p : next) p *= inv;
  }
}

template <class Profile>
bool AdaptiveExactPlanner<Profile>::expand_posterior(Handle u, const TopologyInit& init, bool& any_original) {
  const int t = posteriors_[u].depth;
  const std::span<double> belief = belief_at(t);
  if (t == depth_) {
    PosteriorNode& leaf = posteriors_[u];
    leaf.v_ub = last_decision_value(*model_, belief, Op::max);
    leaf.v_lb = last_decision_value(*model_, belief, leaf.lb_min ? Op::min : Op::max);
    return true;
  }
  if (propagated_.capacity() - propagated_.size() < static_cast<std::size_t>(num_actions_)) return false;
  Handle previous;
  bool ok = true;
  for (int a = 0; a < num_actions_; ++a) {
    const Handle p = propagated_.allocate();
    PosteriorNode& un = posteriors_[u];
    if (previous.valid()) {
      propagated_[previous].next_prop = p;
    } else {
      un.first_prop = p;
    }
    previous = p;
    PropagatedNode& node = propagated_[p];
    node.parent = u;
    node.action = static_cast<std::int16_t>(a);
    node.reward = expected_reward(*model_, belief, a);
    node.original = init.original({detail::propagated_key(un.key, a), t, a, un.informed});
    if (node.original) ++original_nodes_;
    if (!evaluate_propagated(p, init, any_original)) ok = false;
  }
  combine_posterior(posteriors_[u]);
  return ok;
}

template <class Profile>
bool AdaptiveExactPlanner<Profile>::evaluate_propagated(Handle p, const TopologyInit& init, bool& any_original) {
  PropagatedNode& node = propagated_[p];
  const PosteriorNode& u = posteriors_[node.parent];
  const int t = u.depth;
  predict(*model_, node.action, belief_at(t), predicted_at(t));
  const bool can_store_children = t + 1 <= stored_depth_;
  if (!node.original) {
    if (!(init.originals_below_simplified() && can_store_children)) {
      collapse_values(node, t);
      return true;
    }
    bool below = false;
    const bool ok = materialize_children(p, init, below);
    PropagatedNode& again = propagated_[p];
    if (!ok || !below) {
      // An all-simplified subtree is worth exactly its table values: store none of it.
      release_children(p);
      collapse_values(again, t);
      if (!ok) capacity_limited_ = true;
      return ok;
    }
    any_original = true;
    combine_propagated(again);
    return true;
  }
  any_original = true;
  if (!can_store_children) {
    on_demand_original_values(node, t, children_lb_min(u, node));
    return true;
  }
  bool below = false;
  if (!materialize_children(p, init, below)) {
    // Out of nodes: keep what this topology can afford; the node stays simplified.
    release_children(p);
    PropagatedNode& again = propagated_[p];
    again.original = false;
    --original_nodes_;
    collapse_values(again, t);
    capacity_limited_ = true;
    return false;
  }
  combine_propagated(propagated_[p]);
  return true;
}

template <class Profile>
bool AdaptiveExactPlanner<Profile>::materialize_children(Handle p, const TopologyInit& init, bool& any_original) {
  // predicted_at(t) holds the predicted belief of p.
  const PropagatedNode& node = propagated_[p];
  const PosteriorNode& u = posteriors_[node.parent];
  const int t = u.depth;
  const bool delta = !node.original;
  const bool informed = u.informed || delta;
  const bool lb_min = children_lb_min(u, node);
  const std::uint64_t key = detail::propagated_key(u.key, node.action);
  const int a = node.action;
  const int labels = delta ? num_states_ : model_->num_observations;
  const std::size_t props_per_child = t + 1 < depth_ ? static_cast<std::size_t>(num_actions_) : 0;
  for (int label = 0; label < labels; ++label) {
    double prob = 0.0;
    std::span<double> child_belief = belief_at(t + 1);
    if (delta) {
      prob = predicted_at(t)[static_cast<std::size_t>(label)];
      if (!(prob > 0.0)) continue;
      set_delta(child_belief, label);
    } else {
      prob = observation_joint(*model_, a, label, predicted_at(t), child_belief);
      if (!(prob > 0.0)) continue;
      const double inv = 1.0 / prob;
      for (double& x : child_belief) x *= inv;
    }
    if (posteriors_.capacity() - posteriors_.size() < 1 ||
        propagated_.capacity() - propagated_.size() < props_per_child) {
      return false;
    }
    const Handle c = attach_child(p, key, delta, label, prob, informed, lb_min);
    // expand_posterior only touches the levels below t, so p's prediction survives.
    if (!expand_posterior(c, init, any_original)) return false;
  }
  return true;
}

template <class Profile>
void AdaptiveExactPlanner<Profile>::collapse_into(double reward, std::span<const double> pred, int depth, bool informed,
                                                  double& ub, double& lb) const {
  const double* vmax = v_max_ + static_cast<std::size_t>(depth + 1) * kMaxStates;
  const double* vmin = v_min_ + static_cast<std::size_t>(depth + 1) * kMaxStates;
  double future_max = 0.0, future_min = 0.0;
  for (int y = 0; y < num_states_; ++y) {
    future_max += pred[static_cast<std::size_t>(y)] * vmax[y];
    future_min += pred[static_cast<std::size_t>(y)] * vmin[y];
  }
  ub = reward + gamma_ * future_max;
  lb = reward + gamma_ * future_min;
  if (lb_rule_ == LbRule::blind && !informed) {
    // The POMDP policy "act a now, then repeat a' whatever is observed" is
    // worth r + gamma sum_x' b^-(x') W_a'(x'): a lower bound on Q*(b, a), and
    // one at least as high as the worst policy's.
    for (int b = 0; b < num_actions_; ++b) {
      const double* fixed =
          v_fixed_ + (static_cast<std::size_t>(b) * (kMaxDepth + 1) + static_cast<std::size_t>(depth + 1)) * kMaxStates;
      double future = 0.0;
      for (int y = 0; y < num_states_; ++y) future += pred[static_cast<std::size_t>(y)] * fixed[y];
      const double fixed_lb = reward + gamma_ * future;
      if (fixed_lb > lb) lb = fixed_lb;
    }
  }
}

template <class Profile>
void AdaptiveExactPlanner<Profile>::on_demand_into(std::span<const double> belief, int action, int depth,
                                                   bool children_min, std::span<double> work, double& ub,
                                                   double& lb) const {
  ub = original_action_value(*model_, belief, action, depth, depth_, Op::max, work);
  lb = children_min ? original_action_value(*model_, belief, action, depth, depth_, Op::min, work) : ub;
}

template <class Profile>
void AdaptiveExactPlanner<Profile>::combine_posterior(PosteriorNode& u) {
  if (!u.first_prop.valid()) return;  // a leaf keeps its own values
  double ub = -std::numeric_limits<double>::infinity();
  double lb = u.lb_min ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (Handle h = u.first_prop; h.valid(); h = propagated_[h].next_prop) {
    const PropagatedNode& p = propagated_[h];
    if (p.ub > ub) ub = p.ub;
    lb = combine(u.lb_min ? Op::min : Op::max, lb, p.lb);
  }
  u.v_ub = ub;
  u.v_lb = lb;
}

template <class Profile>
bool AdaptiveExactPlanner<Profile>::combine_propagated(PropagatedNode& p) {
  double future_ub = 0.0, future_lb = 0.0;
  for (Handle c = p.first_child; c.valid(); c = posteriors_[c].next_sibling) {
    const PosteriorNode& child = posteriors_[c];
    future_ub += child.prob * child.v_ub;
    future_lb += child.prob * child.v_lb;
  }
  const double ub = p.reward + gamma_ * future_ub;
  const double lb = p.reward + gamma_ * future_lb;
  const bool changed = !same_value(p.ub, ub) || !same_value(p.lb, lb);
  p.ub = ub;
  p.lb = lb;
  return changed;
}

template <class Profile>
void AdaptiveExactPlanner<Profile>::release_children(Handle p) {
  Handle c = propagated_[p].first_child;
  while (c.valid()) {
    const Handle next = posteriors_[c].next_sibling;
    Handle q = posteriors_[c].first_prop;
    while (q.valid()) {
      const Handle next_q = propagated_[q].next_prop;
      release_children(q);
      if (propagated_[q].original) --original_nodes_;
      propagated_.release(q);
      q = next_q;
    }
    posteriors_.release(c);
    c = next;
  }
  propagated_[p].first_child = Handle{};
}

template <class Profile>
Handle AdaptiveExactPlanner<Profile>::attach_child(Handle p, std::uint64_t key, bool delta, int label, double prob,
                                                   bool informed, bool lb_min) {
  const PosteriorNode& u = posteriors_[propagated_[p].parent];
  const double reach = u.reach * prob;
  const auto depth = static_cast<std::uint8_t>(u.depth + 1);
  const Handle c = posteriors_.allocate();
  PosteriorNode& child = posteriors_[c];
  child.key = detail::posterior_key(key, delta, label);
  child.prob = prob;
  child.reach = reach;
  child.parent = p;
  child.label = label;
  child.depth = depth;
  child.delta = delta;
  child.informed = informed;
  child.lb_min = lb_min;
  PropagatedNode& parent = propagated_[p];
  child.next_sibling = parent.first_child;
  parent.first_child = c;
  return c;
}

template <class Profile>
bool AdaptiveExactPlanner<Profile>::room_for_children(std::size_t n, int depth) {
  const std::size_t props_per_child = depth + 1 < depth_ ? static_cast<std::size_t>(num_actions_) : 0;
  if (posteriors_.capacity() - posteriors_.size() >= n &&
      propagated_.capacity() - propagated_.size() >= n * props_per_child)
    return true;
  capacity_limited_ = true;
  return false;
}

template <class Profile>
std::size_t AdaptiveExactPlanner<Profile>::children_needed(const PropagatedNode& p, int depth) {
  // p is about to become original: count the observations it can produce.
  std::size_t n = 0;
  for (int z = 0; z < model_->num_observations; ++z) {
    if (observation_joint(*model_, p.action, z, predicted_at(depth), {joint_, static_cast<std::size_t>(num_states_)}) >
        0.0)
      ++n;
  }
  return n;
}

template <class Profile>
bool AdaptiveExactPlanner<Profile>::switch_to_original(Handle p) {
  const Handle u = propagated_[p].parent;
  const int t = posteriors_[u].depth;
  regenerate_belief(u);
  const int a = propagated_[p].action;
  predict(*model_, a, belief_at(t), predicted_at(t));
  const bool store_children = t + 1 <= stored_depth_;
  if (store_children) {
    const std::size_t n = children_needed(propagated_[p], t);
    if (!room_for_children(n, t)) return false;
  }
  PropagatedNode& node = propagated_[p];
  node.original = true;
  ++original_nodes_;
  if (store_children) {
    // New nodes below a switched node start simplified: refinement stays incremental.
    const FractionTopology all_simplified(0.0, 0);
    bool below = false;
    const bool ok = materialize_children(p, all_simplified, below);
    SEXTANT_CHECK(ok);  // capacity was checked above
    combine_propagated(propagated_[p]);
    for (Handle c = propagated_[p].first_child; c.valid(); c = posteriors_[c].next_sibling) push_candidates_below(c);
  } else {
    on_demand_original_values(node, t, children_lb_min(posteriors_[u], node));
  }
  propagate_up(p);
  return true;
}

template <class Profile>
void AdaptiveExactPlanner<Profile>::propagate_up(Handle p) {
  Handle q = p;
  for (;;) {
    PosteriorNode& u = posteriors_[propagated_[q].parent];
    const double old_ub = u.v_ub, old_lb = u.v_lb;
    combine_posterior(u);
    if (!u.parent.valid()) break;  // the root: its actions' bounds are read below
    // A value that did not change at all lets the walk up stop: the paper's early stop.
    if (same_value(old_ub, u.v_ub) && same_value(old_lb, u.v_lb)) break;
    q = u.parent;
    if (!combine_propagated(propagated_[q])) break;
  }
  read_root();
}

template <class Profile>
bool AdaptiveExactPlanner<Profile>::ranks_before(const Candidate& a, const Candidate& b) {
  if (a.score > b.score) return true;
  if (a.score < b.score) return false;
  if (a.depth != b.depth) return a.depth < b.depth;  // ties: shallower first
  return a.prop < b.prop;
}

template <class Profile>
void AdaptiveExactPlanner<Profile>::push_candidate(Handle h) {
  const PropagatedNode& p = propagated_[h];
  if (!is_candidate(p)) return;
  const PosteriorNode& u = posteriors_[p.parent];
  // The score never changes: a collapsed node's bounds depend on its belief only.
  Candidate c{h.index, u.reach * discount_powers_[u.depth] * (p.ub - p.lb), u.depth};
  SEXTANT_CHECK(candidate_count_ < Profile::kMaxPropagatedNodes);  // one entry per propagated node at most
  if (strategy_ == Strategy::random) {
    candidates_[candidate_count_++] = c;
    return;
  }
  // Sift up in the max-heap.
  std::size_t i = candidate_count_++;
  while (i > 0) {
    const std::size_t parent = (i - 1) / 2;
    if (!ranks_before(c, candidates_[parent])) break;
    candidates_[i] = candidates_[parent];
    i = parent;
  }
  candidates_[i] = c;
}

template <class Profile>
typename AdaptiveExactPlanner<Profile>::Candidate AdaptiveExactPlanner<Profile>::pop_best() {
  const Candidate top = candidates_[0];
  const Candidate last = candidates_[--candidate_count_];
  std::size_t i = 0;
  for (;;) {
    const std::size_t left = 2 * i + 1;
    if (left >= candidate_count_) break;
    std::size_t child = left;
    if (left + 1 < candidate_count_ && ranks_before(candidates_[left + 1], candidates_[left])) child = left + 1;
    if (!ranks_before(candidates_[child], last)) break;
    candidates_[i] = candidates_[child];
    i = child;
  }
  if (candidate_count_ > 0) candidates_[i] = last;
  return top;
}

template <class Profile>
void AdaptiveExactPlanner<Profile>::push_candidates_below(Handle u) {
  for (Handle h = posteriors_[u].first_prop; h.valid(); h = propagated_[h].next_prop) {
    push_candidate(h);
    for (Handle c = propagated_[h].first_child; c.valid(); c = posteriors_[c].next_sibling) push_candidates_below(c);
  }
}

template <class Profile>
bool AdaptiveExactPlanner<Profile>::dominated(Handle h) const {
  // At a max node an action whose ub is below a sibling's lb moves neither
  // bound of that node, and never will again: ub only falls and lb only rises.
  // At the root this is "outside the leader's overlap".
  for (;;) {
    const PropagatedNode& p = propagated_[h];
    const PosteriorNode& u = posteriors_[p.parent];
    if (!u.lb_min) {
      for (Handle s = u.first_prop; s.valid(); s = propagated_[s].next_prop) {
        if (p.ub < propagated_[s].lb) return true;
      }
    }
    if (!u.parent.valid()) return false;
    h = u.parent;
  }
}

template <class Profile>
std::size_t AdaptiveExactPlanner<Profile>::select_gap(Candidate* out, std::size_t k) {
  std::size_t n = 0;
  while (n < k && candidate_count_ > 0) {
    const Candidate c = pop_best();
    if (prune_dominated_ && dominated(Handle{c.prop})) continue;  // dropped for good
    out[n++] = c;
  }
  return n;
}

template <class Profile>
std::size_t AdaptiveExactPlanner<Profile>::select_random(Candidate* out, std::size_t k, int iteration) {
  // k simplified nodes uniformly at random, without replacement.
  const RandomStream stream(seed_, static_cast<std::uint64_t>(iteration) + 1, Purpose::topology);
  std::size_t n = 0;
  while (n < k && candidate_count_ > 0) {
    const std::uint32_t j = stream.below(static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(candidate_count_));
    out[n++] = candidates_[j];
    candidates_[j] = candidates_[--candidate_count_];
  }
  return n;
}

template <class Profile>
void AdaptiveExactPlanner<Profile>::read_root() {
  if (depth_ == 0) return;
  int a = 0;
  for (Handle h = posteriors_[root_].first_prop; h.valid(); h = propagated_[h].next_prop, ++a) {
    root_ub_[a] = propagated_[h].ub;
    root_lb_[a] = propagated_[h].lb;
  }
}

template <class Profile>
int AdaptiveExactPlanner<Profile>::leader() const {
  int best = 0;
  for (int a = 1; a < num_actions_; ++a) {
    if (root_lb_[a] > root_lb_[best]) best = a;
  }
  return best;
}

template <class Profile>
bool AdaptiveExactPlanner<Profile>::separated(int a_bar) const {
  for (int a = 0; a < num_actions_; ++a) {
    if (a != a_bar && !(root_lb_[a_bar] > root_ub_[a])) return false;
  }
  return true;
}

template <class Profile>
void AdaptiveExactPlanner<Profile>::fill_result(AdaptiveResult& r) const {
  r.action = leader();
  r.certified = separated(r.action);
  double regret = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < num_actions_; ++a) {
    if (a != r.action && root_ub_[a] - root_lb_[r.action] > regret) regret = root_ub_[a] - root_lb_[r.action];
  }
  r.regret_bound = num_actions_ > 1 ? regret : 0.0;
  r.original_nodes = original_nodes_;
  r.stored_posterior_nodes = posteriors_.size();
  r.stored_propagated_nodes = propagated_.size();
  r.capacity_limited = capacity_limited_;
}

}  // namespace sextant::exact
