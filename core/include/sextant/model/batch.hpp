#pragma once
// The optional batch hooks of a model, and the functions the planners call
// either way. The deepest level of a tree evaluates |A|^d C^d rewards per
// session, so a model that does that work in loops over arrays (which the
// compiler vectorises) saves most of a session's time. Each hook must give
// exactly the values of the scalar calls, bit for bit, so that results do
// not depend on which path ran (the conformance kit checks).
//
//   void rewards(const State* xs, std::size_t n, double* out) const;
//       out[i] = reward(xs[i], 0), for a state-only reward.
//   void draw_noises(const RandomStream& s, std::size_t n, Noise* out) const;
//       out[i] = draw_noise(s, i).
//   void successor_rewards(const State& x, int a, const Noise* noise, std::size_t n, double* out) const;
//       out[i] = reward(apply(x, a, noise[i]), 0), for a state-only reward.
//
// And one hook that splits the likelihood, for models whose log O(z | x', a)
// spends most of its work on x' alone (a nearest beacon, a variance, its log):
//   struct LikelihoodTerms;  // a PlainValue: what log_observation needs of x' and a
//   LikelihoodTerms likelihood_terms(const State& x, int a) const;
//   double log_observation_with(const Observation& z, const LikelihoodTerms& t) const;
//       log_observation_with(z, likelihood_terms(x, a)) == log_observation(z, x, a).
// The C children and leaves of a propagated node weigh the same N particles
// under C observations, so the engine computes the terms once per particle
// and node instead of once per particle and observation.
#include <cstddef>
#include <cstdint>

#include "sextant/model/generative_model.hpp"

namespace sextant::model {

template <typename M>
concept HasBatchRewards = requires(const M& m, const typename M::State* xs, std::size_t n, double* out) {
  m.rewards(xs, n, out);
};

template <typename M>
concept HasBatchNoise = requires(const M& m, const RandomStream& s, std::size_t n, typename M::Noise* out) {
  m.draw_noises(s, n, out);
};

template <typename M>
concept HasSuccessorRewards = requires(const M& m, const typename M::State& x, int a, const typename M::Noise* noise,
                                       std::size_t n, double* out) {
  m.successor_rewards(x, a, noise, n, out);
};

template <typename M>
concept HasLikelihoodTerms = requires(const M& m, const typename M::State& x, const typename M::Observation& z, int a,
                                      const typename M::LikelihoodTerms& t) {
  requires PlainValue<typename M::LikelihoodTerms>;
  { m.likelihood_terms(x, a) } -> std::same_as<typename M::LikelihoodTerms>;
  { m.log_observation_with(z, t) } -> std::convertible_to<double>;
};

// R(x_i, .) for n states of a model whose reward is state-only.
template <GenerativeModel M>
void state_rewards(const M& m, const typename M::State* xs, std::size_t n, double* out) {
  if constexpr (HasBatchRewards<M>) {
    m.rewards(xs, n, out);
  } else {
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<double>(m.reward(xs[i], 0));
  }
}

// draw_noise(stream, i) for i < n.
template <GenerativeModel M>
void transition_noises(const M& m, const RandomStream& stream, std::size_t n, typename M::Noise* out) {
  if constexpr (HasBatchNoise<M>) {
    m.draw_noises(stream, n, out);
  } else {
    for (std::size_t i = 0; i < n; ++i) out[i] = m.draw_noise(stream, static_cast<std::uint32_t>(i));
  }
}

// out[i] = R(apply(x, a, noise[i]), .) for a state-only reward (the deepest
// level under a simplified node: C successors of one state). `scratch` (n
// states) serves the scalar fallback.
template <GenerativeModel M>
void successor_rewards(const M& m, const typename M::State& x, int a, const typename M::Noise* noise, std::size_t n,
                       typename M::State* scratch, double* out) {
  if constexpr (HasSuccessorRewards<M>) {
    m.successor_rewards(x, a, noise, n, out);
  } else {
    for (std::size_t i = 0; i < n; ++i) scratch[i] = m.apply(x, a, noise[i]);
    state_rewards(m, scratch, n, out);
  }
}

}  // namespace sextant::model
