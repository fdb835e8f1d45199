#pragma once
// The building blocks both sparse-sampling planners share (docs/algorithm.md
// section 6): one posterior and one propagated buffer per depth (particle sets
// are regenerated along a path, never stored per node), and the functions
// that build a node's children from the common random numbers.
//
// Every draw is a pure function of (seed, node key, purpose, index):
//   posterior u: motion key m_u = child_key(key_u, kPropagatedTag, kPropagatedTag);
//     particle i (or successor i of a delta) moves with the noise of draw i of
//     (m_u, transition), child j picks its particle with draw j of
//     (m_u, particle_pick) - shared by every action (common random numbers
//     across actions: each action's estimate keeps its distribution, the
//     comparison between actions gets less noisy, and the noise is drawn once
//     per node instead of once per action);
//   child j of (u, a): key = child_key(key_u, a, j);
//     its observation is draw 0 of (key, observation), its resampling draw 0 of (key, resample).
// So a simplified child j (delta(x_j)) holds exactly the state from which the
// original child j draws its observation, and the full planner and the
// adaptive planner at tau_Z compute the same numbers in the same order.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "sextant/base/deadline.hpp"
#include "sextant/base/random.hpp"
#include "sextant/model/batch.hpp"
#include "sextant/model/knowledge.hpp"
#include "sextant/sparse/leaf_memo.hpp"
#include "sextant/sparse/mean_bounds.hpp"
#include "sextant/sparse/particle_belief.hpp"
#include "sextant/sparse/profile_limits.hpp"
#include "sextant/sparse/sparse_types.hpp"

namespace sextant::sparse {

inline constexpr std::uint32_t kPropagatedTag = 0xFFFFFFFFu;

// The key of propagated node (u, a): names it for the topology draws.
inline std::uint64_t propagated_key(std::uint64_t key_u, int action) {
  return child_key(key_u, static_cast<std::uint32_t>(action), kPropagatedTag);
}
// The key of u's motion and pick streams (shared by its actions).
inline std::uint64_t motion_key(std::uint64_t key_u) { return child_key(key_u, kPropagatedTag, kPropagatedTag); }

// v[0] + ... + v[n-1] in a fixed order that vectorises: eight running sums
// (lane l takes v[l], v[l + 8], ...), then added pairwise. The same on every
// target (no reassociation is left to the compiler); a sequential sum of the
// C leaf rewards would be a chain of C dependent additions per node.
inline double lane_sum(const double* v, std::size_t n) {
  constexpr std::size_t kLanes = 8;
  double s[kLanes] = {};
  std::size_t i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    for (std::size_t l = 0; l < kLanes; ++l) s[l] += v[i + l];
  }
  for (std::size_t l = 0; i + l < n; ++l) s[l] += v[i + l];
  return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
}

// The frontier policies' values L_q(x) of the propagated particles of one
// level (model/knowledge.hpp): every leaf of a propagated node reweights the
// same particles, so they are computed once per node, not once per leaf.
template <std::size_t N, bool Enabled>
struct FrontierPolicyCache {};
template <std::size_t N>
struct FrontierPolicyCache<N, true> {
  std::array<double, N* static_cast<std::size_t>(model::kMaxFrontierPolicies)> values{};
  int count = 0;   // the model's policies
  int level = -1;  // the level whose propagated particles `values` holds; -1: none
  const double* row(std::size_t m) const {
    return values.data() + m * static_cast<std::size_t>(model::kMaxFrontierPolicies);
  }
};

// The likelihood terms (model/batch.hpp) of one level's propagated
// particles: computed on the first observation weighed after propagate_all,
// reused by the other C - 1 children and leaves of the node.
template <typename Model, std::size_t N, bool Enabled>
struct LikelihoodTermCache {};
template <typename Model, std::size_t N>
struct LikelihoodTermCache<Model, N, true> {
  std::array<typename Model::LikelihoodTerms, N> terms{};
  bool ready = false;  // terms holds the current propagated particles'
};

// Max and min of max_a r(b, a) / min_a r(b, a) at a leaf (depth d); with
// frontier policies (model/knowledge.hpp), over the actions and the policies.
struct LeafValue {
  double max = 0.0;
  double min = 0.0;
};

// The extremes over a level's propagated particles of R(x, b), for each
// action b, and of the terminal value h(x) (infinite without one): what the
// focused planner's cheap bound at the deepest level needs, gathered by the
// predictive leaf's own pass over the same values.
template <int Actions>
struct PropagatedExtremes {
  double least[Actions] = {};
  double greatest = -std::numeric_limits<double>::infinity();  // over every b
  double h_least = std::numeric_limits<double>::infinity();
  double h_greatest = -std::numeric_limits<double>::infinity();
};

template <model::GenerativeModel Model, typename Profile>
class SparseEngine {
  static_assert(fits_sparse_engine<Profile>());

 public:
  using State = typename Model::State;
  using Observation = typename Model::Observation;
  using Noise = typename Model::Noise;
  static constexpr std::size_t kN = Profile::kMaxParticles;
  static constexpr std::size_t kNoise = kN > static_cast<std::size_t>(Profile::kMaxObsSamples)
                                            ? kN
                                            : static_cast<std::size_t>(Profile::kMaxObsSamples);
  static constexpr int kA = Profile::kMaxActions;

  struct Level {
    ParticleBelief<State, kN> post;  // the posterior's particles (when !delta)
    bool delta = false;              // the posterior is delta(delta_state)
    State delta_state{};
    std::array<double, kN> cumulative{};  // cumulative weights of post, for picks
    // pick[j]: the particle child j of every action starts from (drawn once per
    // node, on first use, as the pick stream is shared by the actions; a node
    // whose children are never built, such as a leaf-expectation node at
    // depth d - 1, draws none).
    std::array<std::uint16_t, Profile::kMaxObsSamples> pick{};
    bool picks_drawn = false;
    std::array<Noise, kNoise> noise{};  // transition noise i of this node (all actions)
    std::uint64_t key = 0;
    std::array<State, kN> prop{};          // propagated states of the current action
    std::array<double, kN> prop_reward{};  // R(prop_i) when the reward is state-only
    std::size_t prop_size = 0;
    LeafMemo<Observation, LeafValue> leaves;           // original_leaf's values for prop, by observation
    LeafMemo<Observation, MeanBounds> bounded_leaves;  // original_leaf_bounds' intervals, likewise
    // Takes no room for a model without the hook.
    [[no_unique_address]] LikelihoodTermCache<Model, kN, model::HasLikelihoodTerms<Model>> likelihood;
  };

  // Held by a plan call for its whole length: the engine reads the caller's
  // model and deadline only while that call runs and forgets them when it
  // returns, so a deadline that was a temporary of the call (NoDeadline{})
  // cannot be read after it is gone.
  class [[nodiscard]] Session {
   public:
    explicit Session(SparseEngine& engine) : engine_(&engine) {}
    ~Session() {
      engine_->model_ = nullptr;
      engine_->deadline_ = nullptr;
    }
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

   private:
    SparseEngine* engine_;
  };

  // Sets up a session; false if a parameter is outside the profile. The
  // deadline must outlive the session: a temporary does not bind.
  bool begin(const Model& model, const SparseParams& params, const Deadline& deadline) {
    model_ = &model;
    params_ = params;
    deadline_ = &deadline;
    aborted_ = false;
    weight_failures_ = 0;
    num_actions_ = model.num_actions();
    poll_depth_ = params.depth - 2 > 1 ? params.depth - 2 : 1;
    state_only_ = model.state_only_reward();
    discount_ = model.discount();
    inv_c_ = 1.0 / static_cast<double>(params.obs_samples);
    if constexpr (model::HasLeafPolicies<Model>) {
      // The leaf's extra options need the per-action leaf loop.
      if (state_only_) return false;
    }
    if constexpr (model::HasFrontierPolicies<Model>) {
      policies_.level = -1;
      policies_.count = model.frontier_policy_count();
      if (policies_.count < 0 || policies_.count > model::kMaxFrontierPolicies) return false;
    }
    return params.depth >= 1 && params.depth <= Profile::kMaxDepth && params.obs_samples >= 1 &&
           params.obs_samples <= Profile::kMaxObsSamples && params.particles >= 1 &&
           static_cast<std::size_t>(params.particles) <= kN && num_actions_ >= 1 && num_actions_ <= kA;
  }
  bool begin(const Model& model, const SparseParams& params, const Deadline&& deadline) = delete;

  // Copies the root belief into level 0, resampled systematically to N
  // particles when it holds a different number.
  template <std::size_t M>
  void set_root(const ParticleBelief<State, M>& root) {
    Level& l = levels_[0];
    const std::size_t n = static_cast<std::size_t>(params_.particles);
    l.delta = false;
    l.post.set_size(n);
    if (root.size() == n) {
      for (std::size_t i = 0; i < n; ++i) {
        l.post.state(i) = root.state(i);
        l.post.set_log_weight(i, root.log_weight(i));
      }
    } else {
      const RandomStream stream(params_.seed, kSparseRootKey, Purpose::resample);
      const double offset = stream.uniform(0) / static_cast<double>(n);
      double total = 0.0;
      for (std::size_t i = 0; i < root.size(); ++i) total += root.weight(i);
      std::size_t source = 0;
      double cumulative = root.weight(0);
      for (std::size_t k = 0; k < n; ++k) {
        const double position = (offset + static_cast<double>(k) / static_cast<double>(n)) * total;
        while (position >= cumulative && source + 1 < root.size()) cumulative += root.weight(++source);
        l.post.state(k) = root.state(source);
        l.post.set_log_weight(k, 0.0);
      }
    }
    if (l.post.normalise() != Status::ok) ++weight_failures_;
  }

  // --- per-node operations -------------------------------------------------

  // Before expanding the posterior at depth k (key `key`): its transition
  // noise (N draws, or max(N, C) under a delta) and cumulative weights.
  void prepare(int k, std::uint64_t key) {
    Level& l = levels_[k];
    l.key = key;
    const RandomStream motion(params_.seed, motion_key(key), Purpose::transition);
    const std::size_t n = l.delta ? noise_count(params_) : l.post.size();
    model::transition_noises(*model_, motion, n, l.noise.data());
    if (l.delta) return;
    double c = 0.0;
    for (std::size_t i = 0; i < l.post.size(); ++i) {
      c += l.post.weight(i);
      l.cumulative[i] = c;
    }
    l.picks_drawn = false;
  }

  // r(b_k, a) for every action.
  void rewards(int k, double* out) {
    const Level& l = levels_[k];
    const int computed = state_only_ ? 1 : num_actions_;
    if (l.delta) {
      for (int a = 0; a < computed; ++a) out[a] = model_->reward(l.delta_state, a);
      for (int a = computed; a < num_actions_; ++a) out[a] = out[0];
      return;
    }
    if (state_only_) {
      double* values = scratch_rewards_.data();
      model::state_rewards(*model_, &l.post.state(0), l.post.size(), values);
      double s = 0.0;
      for (std::size_t i = 0; i < l.post.size(); ++i) s += l.post.weight(i) * values[i];
      out[0] = s;
    }
    for (int a = state_only_ ? 1 : 0; a < computed; ++a) {
      double s = 0.0;
      for (std::size_t i = 0; i < l.post.size(); ++i) s += l.post.weight(i) * model_->reward(l.post.state(i), a);
      out[a] = s;
    }
    for (int a = computed; a < num_actions_; ++a) out[a] = out[0];
  }

  // Moves every particle of depth k's posterior (or N successors of its delta
  // state) by action a. Needs prepare(k).
  void propagate_all(int k, int a) {
    Level& l = levels_[k];
    l.leaves.clear();
    l.bounded_leaves.clear();
    if constexpr (model::HasLikelihoodTerms<Model>) l.likelihood.ready = false;
    if constexpr (model::HasFrontierPolicies<Model>) {
      if (k == policies_.level) policies_.level = -1;
    }
    if (l.delta) {
      l.prop_size = static_cast<std::size_t>(params_.particles);
      for (std::size_t i = 0; i < l.prop_size; ++i) l.prop[i] = model_->apply(l.delta_state, a, l.noise[i]);
    } else {
      l.prop_size = l.post.size();
      for (std::size_t i = 0; i < l.prop_size; ++i) l.prop[i] = model_->apply(l.post.state(i), a, l.noise[i]);
    }
  }

  // R(prop_i) for the propagated states (state-only rewards; for leaves).
  // With a terminal value h (model/knowledge.hpp) each holds R(x) + gamma h(x):
  // its only readers are the leaves.
  void cache_prop_rewards(int k) {
    Level& l = levels_[k];
    model::state_rewards(*model_, l.prop.data(), l.prop_size, l.prop_reward.data());
    add_terminal_values(l.prop.data(), l.prop_size, l.prop_reward.data());
  }

  // R(prop_i) of a state-only reward, in a scratch row that the next engine
  // call may overwrite (no terminal value: for levels above the deepest).
  const double* propagated_state_rewards(int k) {
    const Level& l = levels_[k];
    model::state_rewards(*model_, l.prop.data(), l.prop_size, scratch_rewards_.data());
    return scratch_rewards_.data();
  }

  // The weighted mean reward of the propagated particles: r(b^-) (leaf_expectation).
  double propagated_expected_reward(int k) const {
    const Level& l = levels_[k];
    double s = 0.0;
    if (l.delta) {
      for (std::size_t i = 0; i < l.prop_size; ++i) s += l.prop_reward[i];
      return s / static_cast<double>(l.prop_size);
    }
    for (std::size_t i = 0; i < l.prop_size; ++i) s += l.post.weight(i) * l.prop_reward[i];
    return s;
  }

  // A leaf's value under level k's propagated particles with their prior
  // weights alone, as if no observation had been made: what the leaves below
  // (k, .) average to when the leaf is linear in its weights, and in
  // expectation at most their mean when it takes a max (the focused planner's
  // deadline estimate). Needs propagate_all(k, .), and cache_prop_rewards(k)
  // for a state-only reward.
  // predictive_leaf(k) with the extremes of the values it averages, over
  // every propagated particle, for rewards that depend on the action. Not
  // inlined: its caller (the focused planner's open) inlines much already,
  // and in a function of its own the model's reward is inlined instead.
  [[gnu::noinline]] LeafValue predictive_leaf_and_extremes(int k, PropagatedExtremes<kA>& extremes) {
    return predictive_leaf<true>(k, &extremes);
  }

  template <bool Gather = false>
  LeafValue predictive_leaf(int k, PropagatedExtremes<kA>* extremes = nullptr) {
    const Level& l = levels_[k];
    if (state_only_) {
      const double v = propagated_expected_reward(k);  // the leaf is its weighted mean reward
      return {v, v};
    }
    std::array<double, kN>& lw = scratch_log_weights_;
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t m = 0; m < l.prop_size; ++m) {
      lw[m] = l.delta ? 0.0 : l.post.log_weight(m);
      if (lw[m] > top) top = lw[m];
    }
    return leaf_from_log_weights<Gather>(k, top, !std::isfinite(top), nullptr, extremes);
  }

  // The best blind return from level k's propagated particles: the max over
  // actions b of the weighted mean of sum_{t=0..steps} gamma^t R(x^t, b),
  // x^0 the propagated particle and x^{t+1} = apply(x^t, b, noise), the
  // noise of step t drawn from RandomStream(seed, child_key(key, t, 0),
  // Purpose::rollout) for every b alike (common random numbers); a terminal
  // value adds gamma^(steps+1) h(x^steps). The focused planner's deadline
  // estimate of a node it has not expanded (docs/algorithm.md section 10):
  // a blind policy ignores the observations, so its value from the node's
  // children equals its value from their common prior, with no observation
  // weight to compute. Needs propagate_all(k, .).
  double best_blind_return(int k, int steps, std::uint64_t key) {
    const Level& l = levels_[k];
    const std::size_t n = l.prop_size;
    State* xs = scratch_states_.data();
    double* values = scratch_rewards_.data();
    const auto weight = [&](std::size_t i) { return l.delta ? 1.0 / static_cast<double>(n) : l.post.weight(i); };
    const auto mean = [&](int b) {
      if (state_only_) {
        model::state_rewards(*model_, xs, n, values);
      } else {
        for (std::size_t i = 0; i < n; ++i) values[i] = model_->reward(xs[i], b);
      }
      double sum = 0.0;
      for (std::size_t i = 0; i < n; ++i) sum += weight(i) * values[i];
      return sum;
    };
    for (std::size_t i = 0; i < n; ++i) xs[i] = l.prop[i];
    const double first = state_only_ ? mean(0) : 0.0;  // R(x^0) is every b's when state-only
    double best = -std::numeric_limits<double>::infinity();
    for (int b = 0; b < num_actions_; ++b) {
      for (std::size_t i = 0; i < n; ++i) xs[i] = l.prop[i];
      double total = 0.0, power = 1.0;
      for (int t = 0;; ++t) {
        total += power * (t == 0 && state_only_ ? first : mean(b));
        if (t == steps) break;
        Noise* noise = scratch_noise_[static_cast<std::size_t>(t)].data();
        if (b == 0) {
          const RandomStream stream(params_.seed, child_key(key, static_cast<std::uint32_t>(t), 0), Purpose::rollout);
          model::transition_noises(*model_, stream, n, noise);
        }
        for (std::size_t i = 0; i < n; ++i) xs[i] = model_->apply(xs[i], b, noise[i]);
        power *= discount_;
      }
      if constexpr (model::HasTerminalValue<Model>) {
        double h = 0.0;
        for (std::size_t i = 0; i < n; ++i) h += weight(i) * model_->terminal_value(xs[i]);
        total += power * discount_ * h;
      }
      best = total > best ? total : best;
    }
    return best;
  }

  // Child j of the original propagated node (k, a): needs propagate_all(k, a).
  // Writes the posterior at depth k + 1.
  void make_original_child(int k, int a, int j, std::uint64_t key_u) {
    Level& l = levels_[k];
    Level& c = levels_[k + 1];
    const std::uint64_t key = child_key(key_u, static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(j));
    const Observation z = child_observation(k, a, j, key);
    c.delta = false;
    c.post.set_size(l.prop_size);
    double* lw = scratch_log_weights_.data();
    posterior_log_weights(k, a, z, lw);
    for (std::size_t m = 0; m < l.prop_size; ++m) {
      c.post.state(m) = l.prop[m];
      c.post.set_log_weight(m, lw[m]);
    }
    if (c.post.normalise() != Status::ok) ++weight_failures_;
    c.post.resample_if_degenerate(RandomStream(params_.seed, key, Purpose::resample), 0);
  }

  // Child j of the simplified propagated node (k, a): delta(x_j), where only
  // the picked particle is moved (O(1) instead of O(N)); under a delta
  // posterior x_j is drawn straight from T(.|x, a).
  void make_simplified_child(int k, int a, int j) {
    levels_[k + 1].delta = true;
    levels_[k + 1].delta_state = simplified_child_state(k, a, j);
  }

  // max_a / min_a r(b_child, a) of original child j at the deepest level
  // (needs propagate_all(k, a) and, for state-only rewards, cache_prop_rewards(k)).
  // The child is not resampled: only its rewards are needed.
  // `per_action` (optional): r(b_child, b) for every action b.
  LeafValue original_leaf(int k, int a, int j, std::uint64_t key_u, double* per_action = nullptr) {
    Level& l = levels_[k];
    const Observation z =
        child_observation(k, a, j, child_key(key_u, static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(j)));
    // Leaves with the same observation have the same value (leaf_memo.hpp).
    const bool memo = per_action == nullptr;
    if (memo) {
      bool failed_before = false;
      if (const LeafValue* held = l.leaves.find(a, z, failed_before)) {
        if (failed_before) ++weight_failures_;
        return *held;
      }
    }
    bool failed = false;
    const LeafValue v = leaf_of(k, a, z, per_action, failed);
    if (memo) l.leaves.add(a, z, v, failed);
    return v;
  }

  // Whether original_leaf_bounds can bound a leaf without the library's exp:
  // a state-only reward (every leaf one weighted mean of prop_reward) and no
  // leaf options beyond it.
  bool leaf_bounds_available() const {
    return state_only_ && !model::HasFrontierPolicies<Model> && !model::HasFrontierFamily<Model>;
  }

  // An interval holding original_leaf(k, a, j, key_u).max (mean_bounds.hpp),
  // where leaf_bounds_available(): the exact value where the leaf memo holds
  // it or no weight is positive, else the weighted mean with an exp of known
  // accuracy, several times cheaper, kept in a memo of its own (an interval
  // must never be read as an exact value).
  MeanBounds original_leaf_bounds(int k, int a, int j, std::uint64_t key_u) {
    Level& l = levels_[k];
    const Observation z =
        child_observation(k, a, j, child_key(key_u, static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(j)));
    bool failed_before = false;
    if (const LeafValue* held = l.leaves.find(a, z, failed_before)) {
      if (failed_before) ++weight_failures_;
      return {held->max, held->max};
    }
    bool unused = false;
    if (const MeanBounds* held = l.bounded_leaves.find(a, z, unused)) return *held;
    const double top = leaf_log_weights(k, a, z);
    if (!std::isfinite(top)) {  // every likelihood zero: the exact leaf's equal weights
      ++weight_failures_;
      const LeafValue v = leaf_from_log_weights(k, top, true, nullptr);
      l.leaves.add(a, z, v, true);
      return {v.max, v.max};
    }
    const MeanBounds b = posterior_mean_bounds(scratch_log_weights_.data(), top, l.prop_reward.data(), l.prop_size);
    l.bounded_leaves.add(a, z, b, false);
    return b;
  }

  // max_a / min_a R(x_j, a) of simplified child j at the deepest level.
  // `per_action` (optional): R(x_j, b) for every action b.
  LeafValue simplified_leaf(int k, int a, int j, double* per_action = nullptr) {
    const State x = simplified_child_state(k, a, j);
    double h = 0.0;
    if constexpr (model::HasTerminalValue<Model>) h = discount_ * model_->terminal_value(x);
    if (state_only_) {
      double r = model_->reward(x, 0);
      if constexpr (model::HasTerminalValue<Model>) r += h;
      if (per_action != nullptr) {
        for (int b = 0; b < num_actions_; ++b) per_action[b] = r;
      }
      return {r, r};
    }
    LeafValue v{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    for (int b = 0; b < num_actions_; ++b) {
      double r = model_->reward(x, b);
      if constexpr (model::HasTerminalValue<Model>) r += h;
      v.max = r > v.max ? r : v.max;
      v.min = r < v.min ? r : v.min;
      if (per_action != nullptr) per_action[b] = r;
    }
    if constexpr (model::HasFrontierPolicies<Model>) {
      for (int q = 0; q < policies_.count; ++q) {
        const double vq = model_->frontier_policy_value(x, q);
        v.max = vq > v.max ? vq : v.max;
        v.min = vq < v.min ? vq : v.min;
      }
    }
    if constexpr (model::HasFrontierFamily<Model>) {
      constexpr double kOne = 1.0;
      add_family(v, model_->frontier_family_value(&x, &kOne, 1, 1.0));
    }
    return v;
  }

  // A frontier family's option at a leaf (model/knowledge.hpp): its best
  // member for the max, its floor for the min.
  void add_family(LeafValue& v, double best) const {
    if constexpr (model::HasFrontierFamily<Model>) {
      const double floor = model_->frontier_family_floor();
      v.max = best > v.max ? best : v.max;
      v.min = floor < v.min ? floor : v.min;
    }
  }

  // Sum over the C simplified children j of (k, a) at the deepest level of
  // R(x_j) (state-only rewards: there max_a = min_a), in one batch: under a
  // delta the C successors of one state in one pass of the model, otherwise
  // the picked particles moved. Summed by lane_sum (a fixed order).
  double simplified_leaf_reward_sum(int k, int a) {
    const Level& l = levels_[k];
    const std::size_t c = static_cast<std::size_t>(params_.obs_samples);
    double* values = scratch_rewards_.data();
    if (l.delta && !model::HasTerminalValue<Model>) {
      model::successor_rewards(*model_, l.delta_state, a, l.noise.data(), c, scratch_states_.data(), values);
    } else {
      for (std::size_t j = 0; j < c; ++j) scratch_states_[j] = simplified_child_state(k, a, static_cast<int>(j));
      model::state_rewards(*model_, scratch_states_.data(), c, values);
      add_terminal_values(scratch_states_.data(), c, values);
    }
    return lane_sum(values, c);
  }

  // Polled at the posteriors of depth k <= max(1, d - 2): between two polls
  // runs at most the subtree of one such posterior (at d >= 3, |A| C nodes at
  // depth d - 1 and their leaves, whatever d is), so a session overruns its
  // deadline by about that much; and the polls are a 1 / (|A| C)^2 share of
  // the nodes (at d = 3, C = 50, |A| = 4: 201 polls per session).
  bool check_deadline(int k) {
    if (!aborted_ && k <= poll_depth_ && deadline_->expired()) aborted_ = true;
    return aborted_;
  }

  // A worker's engine (sparse/workers.hpp) takes the session of `main` and
  // its posterior at depth k (prepared, and propagated by the action whose
  // children it builds, when that node is original), so that children of that
  // posterior can be built and evaluated here, on another thread, while
  // `main` is only read. Its counters start at zero; join() hands them back.
  void fork(const SparseEngine& main, int k) {
    model_ = main.model_;
    deadline_ = main.deadline_;
    params_ = main.params_;
    num_actions_ = main.num_actions_;
    poll_depth_ = main.poll_depth_;
    state_only_ = main.state_only_;
    discount_ = main.discount_;
    inv_c_ = main.inv_c_;
    if constexpr (model::HasFrontierPolicies<Model>) {
      policies_.count = main.policies_.count;
      policies_.level = -1;
    }
    aborted_ = false;
    weight_failures_ = 0;
    levels_[k] = main.levels_[k];
  }
  // Takes back what a forked worker counted, and ends its session.
  void join(SparseEngine& worker) {
    weight_failures_ += worker.weight_failures_;
    aborted_ = aborted_ || worker.aborted_;
    worker.weight_failures_ = 0;
    worker.aborted_ = false;
    worker.model_ = nullptr;
    worker.deadline_ = nullptr;
  }

  Level& level(int k) { return levels_[k]; }
  const SparseParams& params() const { return params_; }
  const Model& model() const { return *model_; }
  int num_actions() const { return num_actions_; }
  bool state_only() const { return state_only_; }
  bool use_leaf_expectation() const { return params_.leaf_expectation && state_only_; }
  // L_q of propagated particle m of level k, for every frontier policy q (the
  // cache the leaves read, filled on first use after propagate_all(k, .)).
  const double* propagated_policy_values(int k, std::size_t m) {
    cache_policy_values(k);
    return policies_.row(m);
  }
  double discount() const { return discount_; }
  double inv_c() const { return inv_c_; }
  bool aborted() const { return aborted_; }
  // The session's deadline, read now (during a session only).
  bool deadline_expired() const { return deadline_->expired(); }
  std::uint64_t weight_failures() const { return weight_failures_; }

 private:
  // Transition noises drawn under a delta: max(N, C), enough for its N
  // propagated particles and for its C simplified children.
  static std::size_t noise_count(const SparseParams& p) {
    return static_cast<std::size_t>(p.particles > p.obs_samples ? p.particles : p.obs_samples);
  }

  // values[i] += gamma h(xs[i]) when the model has a terminal value; nothing otherwise.
  void add_terminal_values(const State* xs, std::size_t n, double* values) const {
    if constexpr (model::HasTerminalValue<Model>) {
      for (std::size_t i = 0; i < n; ++i) values[i] += discount_ * model_->terminal_value(xs[i]);
    } else {
      (void)xs, (void)n, (void)values;
    }
  }

  // The particle child j of (k, a) starts from: by weight, or uniformly under a delta.
  std::size_t pick(int k, int j) {
    Level& l = levels_[k];
    if (l.delta) return draw_pick(k, j);
    if (!l.picks_drawn) draw_picks(k);
    return l.pick[static_cast<std::size_t>(j)];
  }

  // All C picks of a particle posterior, on its first pick. Drawing them late
  // changes no value: they depend only on the node's key and weights. Out of
  // line, so that pick() stays small enough to inline in the leaf loops.
  [[gnu::noinline]] void draw_picks(int k) {
    Level& l = levels_[k];
    for (int c = 0; c < params_.obs_samples; ++c) l.pick[static_cast<std::size_t>(c)] = draw_pick(k, c);
    l.picks_drawn = true;
  }

  std::uint16_t draw_pick(int k, int j) const {
    const Level& l = levels_[k];
    const RandomStream picks(params_.seed, motion_key(l.key), Purpose::particle_pick);
    if (l.delta) {
      return static_cast<std::uint16_t>(
          picks.below(static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(l.prop_size)));
    }
    const std::size_t n = l.post.size();
    const double target = picks.uniform(static_cast<std::uint32_t>(j)) * l.cumulative[n - 1];
    // The first index with cumulative > target (n - 1 if none), by a binary
    // search without branches: the comparisons are coin flips, and a
    // mispredicted branch per step cost more than the rest of the pick.
    std::size_t lo = 0, width = n;  // the answer lies in [lo, lo + width)
    while (width > 1) {
      const std::size_t half = width / 2;
      lo += l.cumulative[lo + half - 1] <= target ? half : 0;
      width -= half;
    }
    return static_cast<std::uint16_t>(lo);
  }

  State simplified_child_state(int k, int a, int j) {
    const Level& l = levels_[k];
    if (l.delta) return model_->apply(l.delta_state, a, l.noise[static_cast<std::size_t>(j)]);
    const std::size_t i = pick(k, j);
    return model_->apply(l.post.state(i), a, l.noise[i]);
  }

  // out[m] = the prior log weight of level k's propagated particle m plus
  // log O(z | prop_m, a) (level k propagated by a), through the model's
  // likelihood terms where it has them.
  void posterior_log_weights(int k, int a, const Observation& z, double* out) {
    Level& l = levels_[k];
    const auto prior = [&](std::size_t m) { return l.delta ? 0.0 : l.post.log_weight(m); };
    if constexpr (model::HasLikelihoodTerms<Model>) {
      auto& terms = l.likelihood.terms;
      if (!l.likelihood.ready) {
        for (std::size_t m = 0; m < l.prop_size; ++m) terms[m] = model_->likelihood_terms(l.prop[m], a);
        l.likelihood.ready = true;
      }
      for (std::size_t m = 0; m < l.prop_size; ++m) out[m] = prior(m) + model_->log_observation_with(z, terms[m]);
    } else {
      for (std::size_t m = 0; m < l.prop_size; ++m) out[m] = prior(m) + model_->log_observation(z, l.prop[m], a);
    }
  }

  // original_leaf's value for observation z (level k propagated by a);
  // `failed`: every likelihood was zero (counted in weight_failures()).
  LeafValue leaf_of(int k, int a, const Observation& z, double* per_action, bool& failed) {
    const double top = leaf_log_weights(k, a, z);
    failed = !std::isfinite(top);
    if (failed) ++weight_failures_;
    return leaf_from_log_weights(k, top, failed, per_action);
  }

  // A leaf's log weights for observation z into scratch_log_weights_ (level k
  // propagated by a); returns the largest.
  double leaf_log_weights(int k, int a, const Observation& z) {
    const Level& l = levels_[k];
    double* lw = scratch_log_weights_.data();
    posterior_log_weights(k, a, z, lw);
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t m = 0; m < l.prop_size; ++m) top = lw[m] > top ? lw[m] : top;
    return top;
  }

  // The observation of child j of (k, a), whose key is `key`: drawn in the
  // propagated particle it picks.
  Observation child_observation(int k, int a, int j, std::uint64_t key) {
    return model_->sample_observation(levels_[k].prop[pick(k, j)], a,
                                      RandomStream(params_.seed, key, Purpose::observation), 0);
  }

  // The leaf value of level k's propagated particles under the log weights in
  // scratch_log_weights_ (largest `top`; `failed`: none finite, equal weights).
  // Gather: also the extremes into *extremes (predictive_leaf_and_extremes).
  template <bool Gather = false>
  LeafValue leaf_from_log_weights(int k, double top, bool failed, double* per_action,
                                  PropagatedExtremes<kA>* extremes = nullptr) {
    Level& l = levels_[k];
    if constexpr (Gather) {
      for (int b = 0; b < num_actions_; ++b) extremes->least[b] = std::numeric_limits<double>::infinity();
    }
    std::array<double, kN>& lw = scratch_log_weights_;
    if constexpr (model::HasFrontierPolicies<Model>) cache_policy_values(k);
    // sum of w L_q(x), for each frontier policy q (none without them)
    std::array<double, model::HasFrontierPolicies<Model> ? model::kMaxFrontierPolicies : 0> policy{};
    double r[kA] = {};
    double total = 0.0;
    double terminal = 0.0;  // sum of w h(x) (non-state-only rewards; else inside prop_reward)
    const int computed = state_only_ ? 1 : num_actions_;
    for (std::size_t m = 0; m < l.prop_size; ++m) {
      const double w = failed ? 1.0 : (std::isnan(lw[m]) ? 0.0 : std::exp(lw[m] - top));
      total += w;
      if (state_only_) {
        r[0] += w * l.prop_reward[m];
      } else {
        for (int b = 0; b < computed; ++b) {
          const double v = model_->reward(l.prop[m], b);
          r[b] += w * v;
          if constexpr (Gather) {
            extremes->greatest = v > extremes->greatest ? v : extremes->greatest;
            extremes->least[b] = v < extremes->least[b] ? v : extremes->least[b];
          }
        }
        if constexpr (model::HasTerminalValue<Model>) {
          const double h = model_->terminal_value(l.prop[m]);
          terminal += w * h;
          if constexpr (Gather) {
            extremes->h_greatest = h > extremes->h_greatest ? h : extremes->h_greatest;
            extremes->h_least = h < extremes->h_least ? h : extremes->h_least;
          }
        }
        if constexpr (model::HasFrontierPolicies<Model>) {
          const double* values = policies_.row(m);
          for (int q = 0; q < policies_.count; ++q) policy[static_cast<std::size_t>(q)] += w * values[q];
        }
        if constexpr (model::HasFrontierFamily<Model>) lw[m] = w;  // the family's weights, read below
      }
    }
    LeafValue v{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    for (int b = 0; b < computed; ++b) {
      double rb = r[b] / total;
      if constexpr (model::HasTerminalValue<Model>) {
        if (!state_only_) rb += discount_ * (terminal / total);
      }
      v.max = rb > v.max ? rb : v.max;
      v.min = rb < v.min ? rb : v.min;
      if (per_action != nullptr) per_action[b] = rb;
    }
    if (per_action != nullptr) {
      for (int b = computed; b < num_actions_; ++b) per_action[b] = per_action[0];
    }
    if constexpr (model::HasFrontierPolicies<Model>) {
      for (int q = 0; q < policies_.count; ++q) {
        const double vq = policy[static_cast<std::size_t>(q)] / total;
        v.max = vq > v.max ? vq : v.max;
        v.min = vq < v.min ? vq : v.min;
      }
    }
    if constexpr (model::HasFrontierFamily<Model>) {
      add_family(v, model_->frontier_family_value(l.prop.data(), lw.data(), l.prop_size, total));
    }
    return v;
  }

  std::array<Level, Profile::kMaxDepth + 1> levels_{};
  void cache_policy_values(int k) {
    if (policies_.level == k) return;
    const Level& l = levels_[k];
    for (std::size_t m = 0; m < l.prop_size; ++m) {
      double* row = policies_.values.data() + m * static_cast<std::size_t>(model::kMaxFrontierPolicies);
      for (int q = 0; q < policies_.count; ++q) row[q] = model_->frontier_policy_value(l.prop[m], q);
    }
    policies_.level = k;
  }
  // Empty (and taking no room) for a model without frontier policies.
  [[no_unique_address]] FrontierPolicyCache<kN, model::HasFrontierPolicies<Model>> policies_{};
  std::array<double, kN> scratch_log_weights_{};
  std::array<double, kNoise> scratch_rewards_{};
  std::array<State, kNoise> scratch_states_{};
  // best_blind_return's draws, one row per step below a propagated node
  std::array<std::array<Noise, kN>, Profile::kMaxDepth> scratch_noise_{};
  const Model* model_ = nullptr;
  const Deadline* deadline_ = nullptr;
  SparseParams params_{};
  int num_actions_ = 0;
  int poll_depth_ = 1;  // check_deadline reads the clock at posteriors this deep or shallower
  bool state_only_ = false;
  bool aborted_ = false;
  double discount_ = 1.0;
  double inv_c_ = 1.0;
  std::uint64_t weight_failures_ = 0;
};

}  // namespace sextant::sparse
