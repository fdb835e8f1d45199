#pragma once
// The adaptive exact planner's refinement on an executor (included by
// exact_adaptive.hpp). Most of an iteration is spent switching its chosen
// nodes: regenerating each one's belief, and evaluating its new children (or,
// beyond the stored depth, its original subtree). The chosen nodes are
// collapsed, so none lies below another and a switch reads only its own path
// and the tables: their evaluations are independent tasks, each writing a slot
// of its own. The tree is then changed serially, in the order of the serial
// loop, with the same allocations, the same values and the same walk up: the
// result is the serial planner's, bit for bit, for every number of workers.
//
// A slot holds, for a node whose children are stored, one record per
// observation z: P(z), the child's two values when it is a leaf, then
// (reward, ub, lb) of each of its actions; a P(z) of 0 is a child that is not
// made. For a node evaluated on demand: its ub and lb.

namespace sextant::exact {

template <class Profile>
class AdaptiveExactPlanner<Profile>::SwitchBatch final : public TaskBatch {
 public:
  SwitchBatch(const AdaptiveExactPlanner& planner, const Candidate* chosen, Workers& workers, std::size_t stride)
      : planner_(planner), chosen_(chosen), workers_(workers), stride_(stride) {}
  void run(std::size_t task, std::size_t worker) override {
    planner_.compute_switch(Handle{chosen_[task].prop}, levels_of(workers_.scratch[worker]),
                            workers_.values.subspan(task * stride_, stride_));
  }

 private:
  const AdaptiveExactPlanner& planner_;
  const Candidate* chosen_;
  Workers& workers_;
  std::size_t stride_;
};

template <class Profile>
bool AdaptiveExactPlanner<Profile>::workers_fit(const Workers& w, const TabularPomdp& model,
                                                const AdaptiveOptions& options) const {
  return w.executor != nullptr && w.scratch.size() >= w.executor->workers() &&
         w.values.size() >= switch_values_doubles(model, options);
}

template <class Profile>
std::size_t AdaptiveExactPlanner<Profile>::switch_in_parallel(const Candidate* chosen, std::size_t n,
                                                              Workers& workers) {
  const std::size_t stride = switch_stride(*model_);
  SwitchBatch batch(*this, chosen, workers, stride);
  workers.executor->run(batch, n);
  std::size_t switched = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (apply_switch(Handle{chosen[i].prop}, workers.values.subspan(i * stride, stride))) {
      ++switched;
    } else {
      push_candidate(Handle{chosen[i].prop});  // still simplified: keep it for later
    }
  }
  return switched;
}

template <class Profile>
void AdaptiveExactPlanner<Profile>::compute_switch(Handle p, const Levels& s, std::span<double> out) const {
  const PropagatedNode& node = propagated_[p];
  const PosteriorNode& u = posteriors_[node.parent];
  const int t = u.depth;
  const int a = node.action;
  const TabularPomdp& m = *model_;
  regenerate_into(node.parent, s);
  const std::span<double> belief = level(s.beliefs, t);
  const std::span<double> pred = level(s.predicted, t);
  predict(m, a, belief, pred);
  // As switch_to_original, with p already original.
  const bool lb_min = lb_rule_ == LbRule::paper ? false : u.informed;
  if (t + 1 > stored_depth_) {
    on_demand_into(belief, a, t, lb_min, s.recursion, out[0], out[1]);
    return;
  }
  const std::size_t per_child = 3 + 3 * static_cast<std::size_t>(num_actions_);
  const std::span<double> child = level(s.beliefs, t + 1);
  const std::span<double> child_pred = level(s.predicted, t + 1);
  for (int z = 0; z < m.num_observations; ++z) {
    double* record = out.data() + static_cast<std::size_t>(z) * per_child;
    const double prob = observation_joint(m, a, z, pred, child);
    record[0] = prob;
    if (!(prob > 0.0)) continue;
    const double inv = 1.0 / prob;
    for (double& x : child) x *= inv;
    if (t + 1 == depth_) {
      record[1] = last_decision_value(m, child, Op::max);
      record[2] = last_decision_value(m, child, lb_min ? Op::min : Op::max);
      continue;
    }
    // The child's actions start simplified and collapsed (switch_to_original's topology).
    for (int b = 0; b < num_actions_; ++b) {
      double* values = record + 3 + 3 * static_cast<std::size_t>(b);
      values[0] = expected_reward(m, child, b);
      predict(m, b, child, child_pred);
      collapse_into(values[0], child_pred, t + 1, u.informed, values[1], values[2]);
    }
  }
}

template <class Profile>
bool AdaptiveExactPlanner<Profile>::apply_switch(Handle p, std::span<const double> in) {
  const Handle u = propagated_[p].parent;
  const int t = posteriors_[u].depth;
  const bool store_children = t + 1 <= stored_depth_;
  const std::size_t per_child = 3 + 3 * static_cast<std::size_t>(num_actions_);
  const int labels = model_->num_observations;
  if (store_children) {
    std::size_t n = 0;
    for (int z = 0; z < labels; ++z) {
      if (in[static_cast<std::size_t>(z) * per_child] > 0.0) ++n;
    }
    if (!room_for_children(n, t)) return false;
  }
  PropagatedNode& node = propagated_[p];
  node.original = true;
  ++original_nodes_;
  if (!store_children) {
    node.ub = in[0];
    node.lb = in[1];
    propagate_up(p);
    return true;
  }
  // materialize_children's nodes, in its order of allocation.
  const PosteriorNode& parent_u = posteriors_[u];
  const bool lb_min = children_lb_min(parent_u, node);
  const std::uint64_t key = detail::propagated_key(parent_u.key, node.action);
  for (int z = 0; z < labels; ++z) {
    const double* record = in.data() + static_cast<std::size_t>(z) * per_child;
    const double prob = record[0];
    if (!(prob > 0.0)) continue;
    const Handle c = attach_child(p, key, false, z, prob, parent_u.informed, lb_min);
    if (t + 1 == depth_) {
      posteriors_[c].v_ub = record[1];
      posteriors_[c].v_lb = record[2];
      continue;
    }
    Handle previous;
    for (int b = 0; b < num_actions_; ++b) {
      const Handle q = propagated_.allocate();
      if (previous.valid()) {
        propagated_[previous].next_prop = q;
      } else {
        posteriors_[c].first_prop = q;
      }
      previous = q;
      const double* values = record + 3 + 3 * static_cast<std::size_t>(b);
      PropagatedNode& prop = propagated_[q];
      prop.parent = c;
      prop.action = static_cast<std::int16_t>(b);
      prop.reward = values[0];
      prop.original = false;
      prop.ub = values[1];
      prop.lb = values[2];
    }
    combine_posterior(posteriors_[c]);
  }
  combine_propagated(propagated_[p]);
  for (Handle c = propagated_[p].first_child; c.valid(); c = posteriors_[c].next_sibling) push_candidates_below(c);
  propagate_up(p);
  return true;
}

}  // namespace sextant::exact
