#pragma once
// The conformance kit: the promises of the model interface that the compiler
// cannot check (generative_model.hpp, batch.hpp), checked on sampled states.
// A model that breaks one gives wrong plans without crashing, so a new model
// should pass this before it is planned with (docs/adding-a-model.md).
//
//   const model::ConformanceReport r = model::check_conformance(my_model, states);
//   // r.ok(), or r.failed, r.state, r.action, r.seed, r.index and r.message
//
// No heap, no exceptions, no test framework: it returns a value, so it runs
// in any test and on the microcontroller. States, observations and noise are
// compared byte for byte (that is what "the same numbers on every target"
// means), so those types should have no padding bytes.
//
// In this order, first on the model alone:
//   num_actions   num_actions() >= 1;
//   discount      discount() in (0, 1];
//   max_abs_reward      finite and >= 0;
// then for every sampled state x, action a, seed s and draw index i < draws,
// on the streams (s, key, transition) and (s, key, observation):
//   repeatable    draw_noise, step, apply, sample_observation, log_observation
//                 and reward give the same bits when called again with the
//                 same arguments (a model must not keep hidden state);
//   step_matches_apply  step(x, a, s, i) == apply(x, a, draw_noise(s, i));
//   max_abs_reward      >= |reward| at x and at x' = step(x, a, s, i);
//   state_only_reward   if it says true, reward(x, a) == reward(x, 0) at x, x';
//   observation_likelihood  z sampled in x (and in x') has a finite
//                 log_observation(z, x, a) there;
// then the optional batch hooks, where the model has them, against the
// scalar calls, bit for bit, on n = min(draws, Batch) draws (the likelihood
// terms at x' = step(x, a, s, i) and at x, for z sampled in x');
//   seeded        the noise, and the observations of each sampled state and
//                 action: if at least kVaryThreshold draws differ from the
//                 draw before them in their stream, some draw must differ
//                 from the same draw under another seed, and the reverse (a
//                 model that ignores the seed, or the index);
// then the frontier bound hooks (knowledge.hpp), where the model has them,
// at every sampled state x and k = 1 .. bound_steps, on every checked action,
// seed and draw (x' = step(x, a, s, i)):
//   upper_bound   U(x, k) finite and U(x, k) >= R(x, a) + gamma U(x', k - 1)
//                 for every action; U(x, 0) >= h(x) (0 without a terminal
//                 value);
//   lower_bound   L(x, k) finite, L(x, k) <= U(x, k) when both exist,
//                 L(x, 0) <= h(x) (or 0), and L(x, k) <= R(x, a0) +
//                 gamma L(x', k - 1) for the blind policy's action a0 under
//                 every draw: options.blind_action, or when it is -1 some
//                 one action that meets it at every sampled state, k, seed
//                 and draw (a blind policy cannot depend on the state).
//                 Both compare to a relative kBoundTolerance: an exact bound
//                 meets its inequality with equality, and the two sides are
//                 rounded along different paths.
// The first failure ends the run.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <span>

#include "sextant/base/random.hpp"
#include "sextant/model/batch.hpp"
#include "sextant/model/conformance_report.hpp"
#include "sextant/model/generative_model.hpp"
#include "sextant/model/knowledge.hpp"

namespace sextant::model {

struct ConformanceOptions {
  std::span<const std::uint64_t> seeds{};  // empty: 1, 2, 3
  std::span<const int> actions{};          // empty: every action
  std::uint32_t draws = 16;                // draw indices 0 .. draws - 1 per (state, action, seed)
  std::uint64_t key = 0x5EC7A47C0DEull;    // the node key of the streams
  int bound_steps = 3;                     // the frontier bounds are checked for k = 1 .. bound_steps
  int blind_action = -1;                   // the lower bound's blind action; -1: any one action that holds
};

// The relative slack of the frontier bound checks (upper_bound, lower_bound).
inline constexpr double kBoundTolerance = 1e-9;

// Differences below which "varies" is not concluded (seeded). Both counts
// compare two independent draws (draw i with draw i - 1; draw i under two
// seeds), so for a correct model they are alike: one at kVaryThreshold or
// more with the other at 0 has a probability of about exp(-kVaryThreshold).
inline constexpr std::uint64_t kVaryThreshold = 16;

namespace detail {

template <typename T>
bool same_bytes(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

inline bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// The seed compared with `seed` by the seeded check.
constexpr std::uint64_t other_seed(std::uint64_t seed) { return mix64(seed) | 1u; }

template <GenerativeModel M, std::size_t Batch, typename MakeState>
class ConformanceRun {
  using State = typename M::State;
  using Observation = typename M::Observation;
  using Noise = typename M::Noise;

 public:
  ConformanceRun(const M& m, int num_states, MakeState& make_state, const ConformanceOptions& o)
      : m_(m), num_states_(num_states), make_state_(make_state), o_(o) {
    static constexpr std::uint64_t kDefaultSeeds[] = {1, 2, 3};
    seeds_ = o.seeds.empty() ? std::span<const std::uint64_t>(kDefaultSeeds) : o.seeds;
  }

  ConformanceReport run() {
    if (!basics()) return report_;
    for (int si = 0; si < num_states_; ++si) {
      const State x = make_state_(si);
      for (int k = 0; k < num_actions_to_check(); ++k) {
        const int a = action(k);
        for (const std::uint64_t seed : seeds_) {
          for (std::uint32_t i = 0; i < o_.draws; ++i) {
            if (!sample(si, x, a, seed, i)) return report_;
          }
        }
      }
    }
    if (!batch_hooks()) return report_;
    if (!seeded()) return report_;
    if (!frontier_bounds()) return report_;
    detail::MessageWriter(report_.message).text("ok");
    return report_;
  }

 private:
  int num_actions_to_check() const {
    return o_.actions.empty() ? m_.num_actions() : static_cast<int>(o_.actions.size());
  }
  int action(int k) const { return o_.actions.empty() ? k : o_.actions[static_cast<std::size_t>(k)]; }
  RandomStream transition(std::uint64_t seed) const { return RandomStream(seed, o_.key, Purpose::transition); }
  RandomStream observation(std::uint64_t seed) const { return RandomStream(seed, o_.key, Purpose::observation); }

  // Records the failure; returns false so that callers can `return fail(...)`.
  bool fail(Conformance c, const char* what, int state, int action, bool has_seed, std::uint64_t seed,
            std::int64_t index) {
    report_.failed = c;
    report_.state = state;
    report_.action = action;
    report_.has_seed = has_seed;
    report_.seed = seed;
    report_.index = index;
    detail::MessageWriter w(report_.message);
    w.text(to_string(c)).text(": ").text(what);
    if (state >= 0) w.text("; state ").signed_number(state);
    if (action >= 0) w.text(", action ").signed_number(action);
    if (has_seed) w.text(", seed ").number(seed);
    if (index >= 0) w.text(", index ").signed_number(index);
    return false;
  }
  bool fail_at(Conformance c, const char* what, int state, int action, std::uint64_t seed, std::uint32_t index) {
    return fail(c, what, state, action, true, seed, index);
  }

  bool check(bool condition) {
    ++report_.comparisons;
    return condition;
  }

  bool basics() {
    if (num_states_ < 1 || seeds_.empty() || o_.draws < 1) {
      return fail(Conformance::bad_input, "need at least one state, one seed and one draw", -1, -1, false, 0, -1);
    }
    if (!check(m_.num_actions() >= 1)) {
      return fail(Conformance::num_actions, "num_actions() < 1", -1, -1, false, 0, -1);
    }
    for (int k = 0; k < num_actions_to_check(); ++k) {
      if (action(k) < 0 || action(k) >= m_.num_actions()) {
        return fail(Conformance::bad_input, "an action outside [0, num_actions())", -1, action(k), false, 0, -1);
      }
    }
    const double gamma = static_cast<double>(m_.discount());
    if (!check(gamma > 0.0 && gamma <= 1.0)) {
      return fail(Conformance::discount, "discount() outside (0, 1]", -1, -1, false, 0, -1);
    }
    const double bound = static_cast<double>(m_.max_abs_reward());
    if (!check(std::isfinite(bound) && bound >= 0.0)) {
      return fail(Conformance::max_abs_reward, "max_abs_reward() not finite and >= 0", -1, -1, false, 0, -1);
    }
    return true;
  }

  bool reward_ok(const State& x, int a, int si, std::uint64_t seed, std::uint32_t i, const char* where) {
    const double r = static_cast<double>(m_.reward(x, a));
    if (!check(std::isfinite(r) && std::fabs(r) <= static_cast<double>(m_.max_abs_reward()))) {
      return fail_at(Conformance::max_abs_reward, where, si, a, seed, i);
    }
    return true;
  }

  bool state_only_ok(const State& x, int si, std::uint64_t seed, std::uint32_t i, const char* where) {
    if (!static_cast<bool>(m_.state_only_reward())) return true;
    const double r0 = static_cast<double>(m_.reward(x, 0));
    for (int b = 1; b < m_.num_actions(); ++b) {
      if (!check(same_bits(static_cast<double>(m_.reward(x, b)), r0))) {
        return fail_at(Conformance::state_only_reward, where, si, b, seed, i);
      }
    }
    return true;
  }

  bool likelihood_ok(const State& x, int a, const RandomStream& obs, int si, std::uint64_t seed, std::uint32_t i,
                     const char* where) {
    const Observation z = m_.sample_observation(x, a, obs, i);
    if (!check(std::isfinite(static_cast<double>(m_.log_observation(z, x, a))))) {
      return fail_at(Conformance::observation_likelihood, where, si, a, seed, i);
    }
    return true;
  }

  // Every per-draw check for (state si = x, action a, seed, index i).
  bool sample(int si, const State& x, int a, std::uint64_t seed, std::uint32_t i) {
    const RandomStream t = transition(seed), t_again = transition(seed);
    const RandomStream z = observation(seed), z_again = observation(seed);

    const Noise n = m_.draw_noise(t, i);
    const State next = m_.step(x, a, t, i);
    const State applied = m_.apply(x, a, n);
    const Observation obs = m_.sample_observation(next, a, z, i);
    const double log_o = static_cast<double>(m_.log_observation(obs, next, a));
    const double r = static_cast<double>(m_.reward(x, a));
    const char* again = nullptr;
    if (!check(same_bytes(n, m_.draw_noise(t_again, i)))) again = "draw_noise(s, i) changed on a second call";
    else if (!check(same_bytes(next, m_.step(x, a, t_again, i)))) again = "step(x, a, s, i) changed on a second call";
    else if (!check(same_bytes(applied, m_.apply(x, a, n)))) again = "apply(x, a, noise) changed on a second call";
    else if (!check(same_bytes(obs, m_.sample_observation(next, a, z_again, i)))) {
      again = "sample_observation(x', a, s, i) changed on a second call";
    } else if (!check(same_bits(log_o, static_cast<double>(m_.log_observation(obs, next, a))))) {
      again = "log_observation(z, x', a) changed on a second call";
    } else if (!check(same_bits(r, static_cast<double>(m_.reward(x, a))))) {
      again = "reward(x, a) changed on a second call";
    }
    if (again != nullptr) return fail_at(Conformance::repeatable, again, si, a, seed, i);

    if (!check(same_bytes(next, applied))) {
      return fail_at(Conformance::step_matches_apply, "step(x, a, s, i) != apply(x, a, draw_noise(s, i))", si, a, seed,
                     i);
    }
    if (!reward_ok(x, a, si, seed, i, "|reward(x, a)| above max_abs_reward() or not finite")) return false;
    if (!reward_ok(next, a, si, seed, i,
                   "|reward(x', a)| above max_abs_reward() or not finite, x' = step(x, a, s, i)")) {
      return false;
    }
    if (!state_only_ok(x, si, seed, i, "state_only_reward() is true but reward(x, action) != reward(x, 0)")) {
      return false;
    }
    if (!state_only_ok(next, si, seed, i,
                       "state_only_reward() is true but reward(x', action) != reward(x', 0), x' = step(x, a, s, i)")) {
      return false;
    }
    if (!likelihood_ok(x, a, z, si, seed, i,
                       "z = sample_observation(x, a, s, i) has log_observation(z, x, a) not finite")) {
      return false;
    }
    return likelihood_ok(next, a, z, si, seed, i,
                         "z = sample_observation(x', a, s, i) has log_observation(z, x', a) not finite, "
                         "x' = step(x, a, s, i)");
  }

  std::uint32_t batch_size() const { return o_.draws < Batch ? o_.draws : static_cast<std::uint32_t>(Batch); }

  bool batch_hooks() {
    const std::uint32_t n = batch_size();
    if constexpr (HasBatchNoise<M>) {
      for (const std::uint64_t seed : seeds_) {
        const RandomStream t = transition(seed);
        Noise out[Batch];
        m_.draw_noises(t, n, out);
        for (std::uint32_t i = 0; i < n; ++i) {
          if (!check(same_bytes(out[i], m_.draw_noise(t, i)))) {
            return fail(Conformance::batch_noises, "draw_noises(s, n, out)[i] != draw_noise(s, i)", -1, -1, true, seed,
                        i);
          }
        }
      }
    }
    if constexpr (HasBatchRewards<M> || HasSuccessorRewards<M> || HasLikelihoodTerms<M>) {
      for (int si = 0; si < num_states_; ++si) {
        const State x = make_state_(si);
        for (int k = 0; k < num_actions_to_check(); ++k) {
          for (const std::uint64_t seed : seeds_) {
            if constexpr (HasBatchRewards<M> || HasSuccessorRewards<M>) {
              if (!batch_rewards_at(si, x, action(k), seed, n)) return false;
            }
            if constexpr (HasLikelihoodTerms<M>) {
              if (!likelihood_terms_at(si, x, action(k), seed, n)) return false;
            }
          }
        }
      }
    }
    return true;
  }

  // The split likelihood against log_observation, for observations sampled
  // in the successors of x under a: at the successor and at x itself (a
  // reading that does not fit the state it is weighed in).
  bool likelihood_terms_at(int si, const State& x, int a, std::uint64_t seed,
                           std::uint32_t n) requires HasLikelihoodTerms<M> {
    const RandomStream t = transition(seed), obs = observation(seed);
    for (std::uint32_t i = 0; i < n; ++i) {
      const State next = m_.step(x, a, t, i);
      const Observation z = m_.sample_observation(next, a, obs, i);
      for (const State* at : {&next, &x}) {
        const double split = static_cast<double>(m_.log_observation_with(z, m_.likelihood_terms(*at, a)));
        if (!check(same_bits(split, static_cast<double>(m_.log_observation(z, *at, a))))) {
          return fail_at(Conformance::likelihood_terms,
                         at == &next ? "log_observation_with(z, likelihood_terms(x', a)) != log_observation(z, x', a)"
                                     : "log_observation_with(z, likelihood_terms(x, a)) != log_observation(z, x, a)",
                         si, a, seed, i);
        }
      }
    }
    return true;
  }

  // The reward hooks on the successors of x under a: rewards() on the
  // successor states, successor_rewards() on their noise.
  bool batch_rewards_at(int si, const State& x, int a, std::uint64_t seed, std::uint32_t n) {
    const RandomStream t = transition(seed);
    Noise noise[Batch];
    State next[Batch];
    double scalar[Batch];
    for (std::uint32_t i = 0; i < n; ++i) {
      noise[i] = m_.draw_noise(t, i);
      next[i] = m_.apply(x, a, noise[i]);
      scalar[i] = static_cast<double>(m_.reward(next[i], 0));
    }
    double out[Batch];
    if constexpr (HasBatchRewards<M>) {
      m_.rewards(next, n, out);
      for (std::uint32_t i = 0; i < n; ++i) {
        if (!check(same_bits(out[i], scalar[i]))) {
          return fail_at(Conformance::batch_rewards,
                         "rewards(xs, n, out)[i] != reward(xs[i], 0), xs[i] = step(x, a, s, i)", si, a, seed, i);
        }
      }
    }
    if constexpr (HasSuccessorRewards<M>) {
      m_.successor_rewards(x, a, noise, n, out);
      for (std::uint32_t i = 0; i < n; ++i) {
        if (!check(same_bits(out[i], scalar[i]))) {
          return fail_at(Conformance::successor_rewards,
                         "successor_rewards(x, a, noise, n, out)[i] != reward(apply(x, a, noise[i]), 0)", si, a, seed,
                         i);
        }
      }
    }
    return true;
  }

  // Counts of draws that differ from the draw before them in their stream
  // (index) and from the same draw under another seed (seed).
  struct Variation {
    std::uint64_t index = 0;
    std::uint64_t seed = 0;
  };

  bool seeded() {
    Variation noise;
    for (const std::uint64_t seed : seeds_) {
      const RandomStream t = transition(seed), u = transition(other_seed(seed));
      Noise before = m_.draw_noise(t, 0);
      for (std::uint32_t i = 0; i < o_.draws; ++i) {
        const Noise n = m_.draw_noise(t, i);
        noise.index += i == 0 || same_bytes(n, before) ? 0 : 1;
        noise.seed += same_bytes(n, m_.draw_noise(u, i)) ? 0 : 1;
        before = n;
      }
    }
    if (!varies_alike(noise, "draw_noise", -1, -1)) return false;
    for (int si = 0; si < num_states_; ++si) {
      const State x = make_state_(si);
      for (int k = 0; k < num_actions_to_check(); ++k) {
        const int a = action(k);
        Variation obs;
        for (const std::uint64_t seed : seeds_) {
          const RandomStream z = observation(seed), w = observation(other_seed(seed));
          Observation before = m_.sample_observation(x, a, z, 0);
          for (std::uint32_t i = 0; i < o_.draws; ++i) {
            const Observation o = m_.sample_observation(x, a, z, i);
            obs.index += i == 0 || same_bytes(o, before) ? 0 : 1;
            obs.seed += same_bytes(o, m_.sample_observation(x, a, w, i)) ? 0 : 1;
            before = o;
          }
        }
        if (!varies_alike(obs, "sample_observation", si, a)) return false;
      }
    }
    return true;
  }

  bool varies_alike(const Variation& v, const char* hook, int si, int a) {
    ++report_.comparisons;
    const char* what = nullptr;
    if (v.index >= kVaryThreshold && v.seed == 0) what = " varies with the draw index but never with the seed";
    if (v.seed >= kVaryThreshold && v.index == 0) what = " varies with the seed but never with the draw index";
    if (what == nullptr) return true;
    char text[96];
    std::size_t len = 0;
    for (const char* p : {hook, what}) {
      while (*p != '\0' && len + 1 < sizeof(text)) text[len++] = *p++;
    }
    text[len] = '\0';
    return fail(Conformance::seeded, text, si, a, false, 0, -1);
  }

  // h(x) where the model has a terminal value, else 0: the value of k = 0.
  double terminal(const State& x) const {
    if constexpr (HasTerminalValue<M>) {
      return static_cast<double>(m_.terminal_value(x));
    } else {
      return 0.0;
    }
  }

  static bool at_most(double a, double b) { return a <= b + kBoundTolerance * (1.0 + std::fabs(a) + std::fabs(b)); }

  bool frontier_bounds() {
    if constexpr (HasUpperBound<M> || HasLowerBound<M>) {
      if (o_.blind_action >= m_.num_actions()) {
        return fail(Conformance::bad_input, "blind_action outside [-1, num_actions())", -1, o_.blind_action, false, 0,
                    -1);
      }
      for (int si = 0; si < num_states_; ++si) {
        const State x = make_state_(si);
        if constexpr (HasUpperBound<M>) {
          if (!upper_at(si, x)) return false;
        }
        if constexpr (HasLowerBound<M>) {
          if (!lower_at(si, x)) return false;
        }
      }
      if constexpr (HasLowerBound<M>) {
        if (o_.blind_action < 0 && !some_blind_action()) return false;
      }
    }
    return true;
  }

  // Without a named blind action: one action must keep the lower bound's
  // consistency at every sampled state and k.
  bool some_blind_action() {
    std::uint64_t seed = 0;
    std::uint32_t index = 0;
    for (int a = 0; a < m_.num_actions(); ++a) {
      bool holds = true;
      for (int si = 0; si < num_states_ && holds; ++si) {
        const State x = make_state_(si);
        for (int k = 1; k <= o_.bound_steps && holds; ++k) {
          holds = lower_holds(x, a, k, static_cast<double>(m_.lower_bound(x, k)), &seed, &index);
        }
      }
      if (holds) return true;
    }
    return fail(Conformance::lower_bound,
                "no single action a0 has L(x, k) <= R(x, a0) + gamma L(x', k - 1) at every state, k and draw", -1, -1,
                false, 0, -1);
  }

  bool upper_at(int si, const State& x) {
    const double gamma = static_cast<double>(m_.discount());
    if (!check(at_most(terminal(x), static_cast<double>(m_.upper_bound(x, 0))))) {
      return fail(Conformance::upper_bound, "U(x, 0) below the terminal value h(x) (or 0 without one)", si, -1, false,
                  0, 0);
    }
    for (int k = 1; k <= o_.bound_steps; ++k) {
      const double u = static_cast<double>(m_.upper_bound(x, k));
      if (!check(std::isfinite(u))) {
        return fail(Conformance::upper_bound, "U(x, k) not finite", si, -1, false, 0, k);
      }
      for (int ka = 0; ka < num_actions_to_check(); ++ka) {
        const int a = action(ka);
        for (const std::uint64_t seed : seeds_) {
          const RandomStream t = transition(seed);
          for (std::uint32_t i = 0; i < o_.draws; ++i) {
            const State next = m_.step(x, a, t, i);
            const double backed =
                static_cast<double>(m_.reward(x, a)) + gamma * static_cast<double>(m_.upper_bound(next, k - 1));
            if (!check(at_most(backed, u))) {
              return fail_at(Conformance::upper_bound,
                             "U(x, k) < R(x, a) + gamma U(x', k - 1), x' = step(x, a, s, i), k = bound step", si, a,
                             seed, i);
            }
          }
        }
      }
    }
    return true;
  }

  // Whether L(x, k) <= R(x, a) + gamma L(x', k - 1) at every seed and draw.
  bool lower_holds(const State& x, int a, int k, double l, std::uint64_t* bad_seed, std::uint32_t* bad_index) {
    const double gamma = static_cast<double>(m_.discount());
    for (const std::uint64_t seed : seeds_) {
      const RandomStream t = transition(seed);
      for (std::uint32_t i = 0; i < o_.draws; ++i) {
        const State next = m_.step(x, a, t, i);
        const double backed =
            static_cast<double>(m_.reward(x, a)) + gamma * static_cast<double>(m_.lower_bound(next, k - 1));
        if (!check(at_most(l, backed))) {
          *bad_seed = seed;
          *bad_index = i;
          return false;
        }
      }
    }
    return true;
  }

  bool lower_at(int si, const State& x) {
    if (!check(at_most(static_cast<double>(m_.lower_bound(x, 0)), terminal(x)))) {
      return fail(Conformance::lower_bound, "L(x, 0) above the terminal value h(x) (or 0 without one)", si, -1, false,
                  0, 0);
    }
    for (int k = 1; k <= o_.bound_steps; ++k) {
      const double l = static_cast<double>(m_.lower_bound(x, k));
      if (!check(std::isfinite(l))) {
        return fail(Conformance::lower_bound, "L(x, k) not finite", si, -1, false, 0, k);
      }
      if constexpr (HasUpperBound<M>) {
        if (!check(at_most(l, static_cast<double>(m_.upper_bound(x, k))))) {
          return fail(Conformance::lower_bound, "L(x, k) > U(x, k)", si, -1, false, 0, k);
        }
      }
      std::uint64_t seed = 0;
      std::uint32_t index = 0;
      if (o_.blind_action >= 0 && !lower_holds(x, o_.blind_action, k, l, &seed, &index)) {
        return fail_at(Conformance::lower_bound,
                       "L(x, k) > R(x, a0) + gamma L(x', k - 1) for the blind action a0, x' = step(x, a0, s, i)", si,
                       o_.blind_action, seed, index);
      }
    }
    return true;
  }

  const M& m_;
  int num_states_;
  MakeState& make_state_;
  const ConformanceOptions& o_;
  std::span<const std::uint64_t> seeds_;
  ConformanceReport report_{};
};

}  // namespace detail

// Checks `model` on the states make_state(0) .. make_state(num_states - 1)
// (make_state: int -> State). Batch: the most draws a batch hook is checked
// on at once (arrays of that many states, noises and doubles on the stack).
template <std::size_t Batch = 32, GenerativeModel M, typename MakeState>
ConformanceReport check_conformance(const M& model, int num_states, MakeState make_state,
                                    const ConformanceOptions& options = {}) {
  static_assert(Batch >= 1);
  detail::ConformanceRun<M, Batch, MakeState> run(model, num_states, make_state, options);
  return run.run();
}

// The same on a list of sample states.
template <std::size_t Batch = 32, GenerativeModel M>
ConformanceReport check_conformance(const M& model, std::span<const typename M::State> states,
                                    const ConformanceOptions& options = {}) {
  return check_conformance<Batch>(
      model, static_cast<int>(states.size()), [states](int i) { return states[static_cast<std::size_t>(i)]; }, options);
}

}  // namespace sextant::model
