#pragma once
// The generative model interface of the particle-belief planners, in the
// spirit of DESPOT's deterministic simulative model: the randomness comes in
// as an argument (a counter-based stream and a draw index), so a draw is a
// pure function of (seed, node key, purpose, index) and the planners can share
// random numbers (docs/algorithm.md section 6). Static polymorphism: a model is any
// type meeting the concept; nothing virtual sits in the hot path.
#include <concepts>
#include <cstddef>
#include <cstdint>

#include "sextant/base/random.hpp"

namespace sextant::sparse {

template <typename M>
concept GenerativeModel = requires(const M& m, const typename M::State& x, const typename M::Observation& z, int a,
                                   const RandomStream& stream, std::uint32_t index) {
  typename M::State;
  typename M::Observation;
  // The randomness of one transition, drawn apart from the state and the
  // action: the planners draw it once per (node, particle) and apply it under
  // every action (common random numbers across actions).
  typename M::Noise;
  { m.draw_noise(stream, index) } -> std::same_as<typename M::Noise>;
  { m.apply(x, a, m.draw_noise(stream, index)) } -> std::same_as<typename M::State>;
  { m.num_actions() } -> std::convertible_to<int>;
  { m.discount() } -> std::convertible_to<double>;
  // x' ~ T(.|x, a) from draw `index` of `stream`: apply(x, a, draw_noise(stream, index)).
  { m.step(x, a, stream, index) } -> std::same_as<typename M::State>;
  // z ~ O(.|x', a) from draw `index` of `stream`.
  { m.sample_observation(x, a, stream, index) } -> std::same_as<typename M::Observation>;
  // log O(z|x', a); -infinity when impossible.
  { m.log_observation(z, x, a) } -> std::convertible_to<double>;
  // R(x, a): the expected immediate reward of taking a in x.
  { m.reward(x, a) } -> std::convertible_to<double>;
  // True when R(x, a) does not depend on a (then the deepest level of the tree
  // needs no refinement: docs/algorithm.md section 5).
  { m.state_only_reward() } -> std::convertible_to<bool>;
  // max |R(x, a)|: for the Theorem 3 guarantee.
  { m.max_abs_reward() } -> std::convertible_to<double>;
};

// R(x_i, .) for n states of a model whose reward is state-only. A model may
// provide `rewards(xs, n, out)` to evaluate a batch in one loop (the deepest
// level of the tree calls this millions of times per session); each value must
// equal reward(x_i, 0) exactly, so results do not depend on the path taken.
template <GenerativeModel M>
void state_rewards(const M& m, const typename M::State* xs, std::size_t n, double* out) {
  if constexpr (requires { m.rewards(xs, n, out); }) {
    m.rewards(xs, n, out);
  } else {
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<double>(m.reward(xs[i], 0));
  }
}

// draw_noise(stream, i) for i < n. A model may provide `draw_noises(stream, n,
// out)` to draw them in one batch (every node draws N); the values must be
// the same as one at a time.
template <GenerativeModel M>
void transition_noises(const M& m, const RandomStream& stream, std::size_t n, typename M::Noise* out) {
  if constexpr (requires { m.draw_noises(stream, n, out); }) {
    m.draw_noises(stream, n, out);
  } else {
    for (std::size_t i = 0; i < n; ++i) out[i] = m.draw_noise(stream, static_cast<std::uint32_t>(i));
  }
}

// out[i] = R(apply(x, a, noise[i]), .) for a state-only reward (the deepest
// level under a simplified node: C successors of one state). A model may
// provide `successor_rewards(x, a, noise, n, out)` to do it in one pass;
// `scratch` (n states) serves the fallback. Values as one at a time.
template <GenerativeModel M>
void successor_rewards(const M& m, const typename M::State& x, int a, const typename M::Noise* noise, std::size_t n,
                       typename M::State* scratch, double* out) {
  if constexpr (requires { m.successor_rewards(x, a, noise, n, out); }) {
    m.successor_rewards(x, a, noise, n, out);
  } else {
    for (std::size_t i = 0; i < n; ++i) scratch[i] = m.apply(x, a, noise[i]);
    state_rewards(m, scratch, n, out);
  }
}

}  // namespace sextant::sparse
