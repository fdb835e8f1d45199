#pragma once
// The model interface: the one thing a new problem writes (docs/adding-a-model.md
// walks through it). A model is a generative model in the spirit of DESPOT's
// deterministic simulative model: randomness comes in as an argument (a
// counter-based stream and a draw index), so every draw is a pure function of
// (seed, node key, purpose, index). That is what lets the planners share
// random numbers between actions and between planners, regenerate subtrees
// instead of storing them, and give the same numbers on every target
// (docs/algorithm.md section 6).
//
// Static polymorphism: a model is any type that meets the concept; nothing
// virtual sits in the hot path. The hooks a model must have are below; the
// optional ones are in model/batch.hpp (speed) and model/knowledge.hpp
// (problem knowledge for the tree's frontier). Each says why it exists.
#include <concepts>
#include <cstdint>
#include <type_traits>

#include "sextant/base/random.hpp"

namespace sextant::model {

// States, observations and noise live in fixed-size buffers (particle sets,
// the pool of tree nodes), are copied with memcpy semantics and must mean the
// same on every target: so they are trivially copyable values of fixed size,
// default-constructible (buffers are arrays of them), holding no pointers
// into the model or elsewhere (a rule the compiler cannot check: a pointer
// would differ between targets and break determinism).
template <typename T>
concept PlainValue =
    std::is_trivially_copyable_v<T> && std::is_default_constructible_v<T> && std::is_trivially_destructible_v<T>;

template <typename M>
concept GenerativeModel = requires(const M& m, const typename M::State& x, const typename M::Observation& z, int a,
                                   const RandomStream& stream, std::uint32_t index) {
  // Required types.
  typename M::State;        // the hidden state x
  typename M::Observation;  // what the robot's sensor reports
  // The randomness of one transition, drawn apart from the state and the
  // action: the planners draw it once per (node, particle) and apply it under
  // every action (common random numbers across actions), and the batch hooks
  // draw many at once.
  typename M::Noise;
  requires PlainValue<typename M::State>;
  requires PlainValue<typename M::Observation>;
  requires PlainValue<typename M::Noise>;

  // Required: |A| (actions are 0 .. num_actions() - 1, at most the profile's kMaxActions).
  { m.num_actions() } -> std::convertible_to<int>;
  // Required: gamma in (0, 1] (the planners discount each level of the tree).
  { m.discount() } -> std::convertible_to<double>;
  // Required: the transition split in two, so that noise can be shared:
  // draw_noise(stream, i) is draw i of the stream; apply(x, a, noise) is the
  // deterministic successor. x' = apply(x, a, draw_noise(stream, i)) must be
  // distributed as T(. | x, a).
  { m.draw_noise(stream, index) } -> std::same_as<typename M::Noise>;
  { m.apply(x, a, m.draw_noise(stream, index)) } -> std::same_as<typename M::State>;
  // Required: x' ~ T(. | x, a) from draw `index` of `stream`; must equal
  // apply(x, a, draw_noise(stream, index)) bit for bit (the conformance kit checks).
  { m.step(x, a, stream, index) } -> std::same_as<typename M::State>;
  // Required: z ~ O(. | x', a) from draw `index` of `stream` (x' the state reached).
  { m.sample_observation(x, a, stream, index) } -> std::same_as<typename M::Observation>;
  // Required: log O(z | x', a); -infinity when z is impossible in x'. Every
  // sampled z must have a finite log-likelihood in the state it was sampled
  // from, or particle weights collapse (the conformance kit checks).
  { m.log_observation(z, x, a) } -> std::convertible_to<double>;
  // Required: R(x, a), the expected immediate reward of taking a in x.
  { m.reward(x, a) } -> std::convertible_to<double>;
  // Required: true only when R(x, a) does not depend on a. The planners then
  // evaluate one reward per state instead of |A|, and never refine the tree's
  // deepest level (docs/algorithm.md section 5). A false "true" gives wrong
  // values; the conformance kit checks it on sampled states.
  { m.state_only_reward() } -> std::convertible_to<bool>;
  // Required: an upper bound on |R(x, a)| (for the Theorem 3 error bound).
  { m.max_abs_reward() } -> std::convertible_to<double>;
};

}  // namespace sextant::model
