#pragma once
// The full sparse-sampling planner (Kearns et al. 2002 with particle beliefs;
// the paper's baseline): every propagated node original (tau_Z), C sampled
// observations each, the posterior reweighted. A plain depth-first recursion
// over the engine's per-depth buffers: O(depth * N) memory, no tree.
//
// Q_hat(u, a) = r(b_u, a) + gamma * (1/C) sum_j V_hat(child_j),
// V_hat = max_a Q_hat below depth d and max_a r(b, a) at depth d.
#include <cstdint>
#include <limits>

#include "sextant/base/deadline.hpp"
#include "sextant/sparse/sparse_engine.hpp"
#include "sextant/sparse/workers.hpp"

namespace sextant::sparse {

// Propagated nodes of a depth-d tree: sum_{k<d} |A|^(k+1) C^k.
inline std::uint64_t count_propagated_nodes(int depth, int obs_samples, int num_actions) {
  std::uint64_t total = 0, level = static_cast<std::uint64_t>(num_actions);
  for (int k = 0; k < depth; ++k) {
    total += level;
    level *= static_cast<std::uint64_t>(num_actions) * static_cast<std::uint64_t>(obs_samples);
  }
  return total;
}

template <model::GenerativeModel Model, typename Profile>
class FullSparsePlanner {
  using Engine = SparseEngine<Model, Profile>;

 public:
  using State = typename Model::State;
  using Result = SparseResult<Profile::kMaxActions>;
  static constexpr const char* kName = "full";  // reports name the planner by this

  // What one task of the root batch computes: V_hat of child j of root action a.
  struct ChildValue {
    double value = 0.0;
    bool aborted = false;  // the deadline ended the task's subtree early
  };
  // The parallel workspace (sparse/workers.hpp): the root's |A| C children are
  // the tasks, summed per action in child order as the serial loop does.
  using Workers =
      SparseWorkers<Engine, ChildValue, static_cast<std::size_t>(Profile::kMaxActions) * Profile::kMaxObsSamples>;

  // One planning session from `root`. No heap; the deadline is polled at the
  // shallow levels (SparseEngine::check_deadline) and ends the session with
  // the actions finished so far. It is read only during the call, and must be
  // a named object: a temporary deadline does not bind (the overload without
  // one runs to completion).
  // With `workers` (attached to an executor) the root's children are
  // evaluated as tasks on its workers; the result is the same.
  template <std::size_t M>
  Result plan(const Model& model, const ParticleBelief<State, M>& root, const SparseParams& params,
              const Deadline& deadline, Workers* workers = nullptr) {
    const typename SparseEngine<Model, Profile>::Session session(engine_);
    Result result;
    if (!engine_.begin(model, params, deadline) || root.size() == 0) {
      result.status = Status::invalid_argument;
      return result;
    }
    engine_.set_root(root);
    const int num_actions = engine_.num_actions();
    result.num_actions = num_actions;
    engine_.prepare(0, kSparseRootKey);
    double r[Profile::kMaxActions] = {};
    engine_.rewards(0, r);
    int finished = 0;
    if (workers != nullptr && workers->attached() && !(params.depth == 1 && engine_.use_leaf_expectation())) {
      finished = root_in_parallel(*workers, r, result);
    } else {
      for (int a = 0; a < num_actions; ++a) {
        const double q = q_value(engine_, 0, a, kSparseRootKey, r[a]);
        if (engine_.aborted()) break;
        result.q[a] = result.ub[a] = result.lb[a] = q;
        ++finished;
      }
    }
    result.outcome = Outcome::complete;
    if (finished < num_actions) {
      result.status = Status::deadline_reached;
      result.outcome = Outcome::deadline;
      result.bounds_valid = false;
    }
    result.action = 0;
    for (int a = 1; a < finished; ++a) {
      if (result.q[a] > result.q[result.action]) result.action = a;
    }
    result.certified = false;  // estimates, not bounds: nothing to certify
    double rival = -std::numeric_limits<double>::infinity();
    for (int a = 0; a < finished; ++a) {
      if (a != result.action && result.q[a] > rival) rival = result.q[a];
    }
    result.regret_bound = finished > 1 ? rival - result.q[result.action] : 0.0;
    result.total_nodes = count_propagated_nodes(params.depth, params.obs_samples, num_actions);
    result.original_nodes = result.total_nodes;
    result.guarantee = theorem3_guarantee(params.depth, params.obs_samples, num_actions, model.max_abs_reward(),
                                          model.discount(), params.guarantee_confidence);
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

  std::uint64_t weight_failures() const { return engine_.weight_failures(); }

 private:
  // The root's children as |A| C tasks (task a C + j: child j of action a),
  // then the serial loop's sums, in child order. An action is finished when
  // none of its tasks met the deadline, as in the serial loop.
  int root_in_parallel(Workers& workers, const double* r, Result& result) {
    const SparseParams& p = engine_.params();
    const int num_actions = engine_.num_actions();
    const auto c = static_cast<std::size_t>(p.obs_samples);
    auto task = [&](typename Workers::Slot& slot, std::size_t t) {
      Engine& e = slot.engine;
      const int a = static_cast<int>(t / c);
      const int j = static_cast<int>(t % c);
      if (slot.action != a) {
        e.propagate_all(0, a);
        if (p.depth == 1 && e.state_only()) e.cache_prop_rewards(0);
        slot.action = a;
      }
      ChildValue& out = workers.value(t);
      if (p.depth == 1) {
        out.value = e.original_leaf(0, a, j, kSparseRootKey).max;
      } else {
        e.make_original_child(0, a, j, kSparseRootKey);
        out.value = posterior_value(
            e, 1, child_key(kSparseRootKey, static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(j)));
      }
      out.aborted = e.aborted();
    };
    workers.run(engine_, 0, static_cast<std::size_t>(num_actions) * c, task);
    int finished = 0;
    for (int a = 0; a < num_actions; ++a) {
      double sum = 0.0;
      bool aborted = false;
      for (std::size_t j = 0; j < c; ++j) {
        const ChildValue& v = workers.value(static_cast<std::size_t>(a) * c + j);
        sum += v.value;
        aborted = aborted || v.aborted;
      }
      if (aborted) break;
      result.q[a] = result.ub[a] = result.lb[a] = r[a] + engine_.discount() * (sum * engine_.inv_c());
      ++finished;
    }
    return finished;
  }

  double posterior_value(Engine& e, int k, std::uint64_t key) {
    if (e.check_deadline(k)) return 0.0;
    e.prepare(k, key);
    double r[Profile::kMaxActions] = {};
    e.rewards(k, r);
    double best = -std::numeric_limits<double>::infinity();
    for (int a = 0; a < e.num_actions(); ++a) {
      const double q = q_value(e, k, a, key, r[a]);
      best = q > best ? q : best;
    }
    return best;
  }

  double q_value(Engine& e, int k, int a, std::uint64_t key_u, double r) {
    const SparseParams& p = e.params();
    e.propagate_all(k, a);
    double sum = 0.0;
    if (k == p.depth - 1) {
      if (e.state_only()) e.cache_prop_rewards(k);
      if (e.use_leaf_expectation()) return r + e.discount() * e.propagated_expected_reward(k);
      for (int j = 0; j < p.obs_samples; ++j) sum += e.original_leaf(k, a, j, key_u).max;
    } else {
      for (int j = 0; j < p.obs_samples; ++j) {
        e.make_original_child(k, a, j, key_u);
        sum +=
            posterior_value(e, k + 1, child_key(key_u, static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(j)));
      }
    }
    return r + e.discount() * (sum * e.inv_c());
  }

  SparseEngine<Model, Profile> engine_;
};

}  // namespace sextant::sparse
