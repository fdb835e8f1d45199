#pragma once
// The QMDP-style greedy baseline: the action that would be best if the state
// became known after it,
//     Q(b, a) = sum_i w_i [ R(x_i, a) + gamma V(x_i') ],  x_i' ~ T(. | x_i, a),
// with V the fully observed value of the k = depth - 1 steps that follow:
// the model's upper bound U(x', k) when it has one (model/knowledge.hpp),
// otherwise a lookahead on the state, V_k(x) = max_a R(x, a) + gamma
// V_{k-1}(x'') with one sampled successor per node (the value with the noise
// known, a hindsight estimate) and the frontier value (frontier_value.hpp) at
// V_0. It never acts to learn: what the robot does not know costs it nothing
// in Q, which is the baseline's point on problems such as light-dark.
#include <cstdint>
#include <limits>

#include "sextant/base/deadline.hpp"
#include "sextant/base/random.hpp"
#include "sextant/baseline/frontier_value.hpp"
#include "sextant/model/generative_model.hpp"
#include "sextant/sparse/particle_belief.hpp"
#include "sextant/sparse/sparse_types.hpp"

namespace sextant::baseline {

// The deepest state lookahead; depth - 1 is clamped to it.
inline constexpr int kQmdpMaxLookahead = 4;

template <model::GenerativeModel Model, typename Profile>
class QmdpGreedyPolicy {
 public:
  using State = typename Model::State;
  using Result = sparse::SparseResult<Profile::kMaxActions>;
  static constexpr const char* kName = "qmdp";

  void reset() {}

  template <std::size_t M>
  Result plan(const Model& model, const sparse::ParticleBelief<State, M>& belief, const sparse::SparseParams& params,
              const Deadline& /*deadline*/) {
    Result r;
    r.num_actions = model.num_actions();
    r.bounds_valid = false;
    if (r.num_actions < 1 || r.num_actions > Profile::kMaxActions || belief.size() == 0 || params.depth < 1) {
      r.status = Status::invalid_argument;
      r.outcome = Outcome::invalid;
      return r;
    }
    int k = params.depth - 1;
    if (k > kQmdpMaxLookahead) k = kQmdpMaxLookahead;
    constexpr std::uint64_t kKey = 0x0D3DB00Bull;
    const double gamma = model.discount();
    double best = -std::numeric_limits<double>::infinity();
    for (int a = 0; a < r.num_actions; ++a) {
      double q = 0.0;
      for (std::size_t i = 0; i < belief.size(); ++i) {
        const State& x = belief.state(i);
        // Particle i's own stream; the first step is its draw a, the lookahead's the codes below.
        const RandomStream stream(params.seed, child_key(kKey, static_cast<std::uint32_t>(i), 0), Purpose::transition);
        const State next = model.step(x, a, stream, static_cast<std::uint32_t>(a));
        q += belief.weight(i) * (model.reward(x, a) + gamma * state_value(model, next, k, stream, 1));
      }
      r.q[a] = q;
      if (q > best) {
        best = q;
        r.action = a;
      }
    }
    return r;
  }

 private:
  // V_k(x) on one stream; draw indices follow the path (a fixed-size code).
  static double state_value(const Model& model, const State& x, int k, const RandomStream& stream, std::uint32_t path) {
    if constexpr (model::HasUpperBound<Model>) {
      (void)stream, (void)path;
      return model.upper_bound(x, k);
    } else {
      if (k == 0) return frontier_value(model, x, 0);
      const int a_count = model.num_actions();
      double best = -std::numeric_limits<double>::infinity();
      for (int a = 0; a < a_count; ++a) {
        const std::uint32_t child =
            path * static_cast<std::uint32_t>(Profile::kMaxActions + 1) + static_cast<std::uint32_t>(a) + 1;
        const State next = model.step(x, a, stream, child);
        const double v = model.reward(x, a) + model.discount() * state_value(model, next, k - 1, stream, child);
        if (v > best) best = v;
      }
      return best;
    }
  }
};

}  // namespace sextant::baseline
