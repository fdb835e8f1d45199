#pragma once
// What the conformance kit (model/conformance.hpp) reports: the first check
// that failed, where (sampled state, action, seed, draw index) and a message,
// all in a fixed-size value, so that it can be printed by any test framework
// or sent over a link from a microcontroller.
#include <cstddef>
#include <cstdint>

namespace sextant::model {

// The checks, in the order the kit runs them.
enum class Conformance : std::uint8_t {
  ok,
  bad_input,               // the kit's own inputs: no state, no seed, no draw, an action out of range
  num_actions,             // num_actions() >= 1
  discount,                // discount() in (0, 1]
  repeatable,              // the same stream and index give the same numbers twice
  step_matches_apply,      // step(x, a, s, i) == apply(x, a, draw_noise(s, i)), bit for bit
  max_abs_reward,          // finite, and >= |reward(x, a)| on the sampled and successor states
  state_only_reward,       // when it says true: reward(x, a) == reward(x, 0) for every action
  observation_likelihood,  // log_observation(z, x, a) finite for z sampled in x
  batch_noises,            // draw_noises(s, n, out)[i] == draw_noise(s, i)
  batch_rewards,           // rewards(xs, n, out)[i] == reward(xs[i], 0)
  successor_rewards,       // successor_rewards(x, a, noise, n, out)[i] == reward(apply(x, a, noise[i]), 0)
  likelihood_terms,        // log_observation_with(z, likelihood_terms(x, a)) == log_observation(z, x, a)
  seeded,                  // draws that vary with the index also vary with the seed, and the reverse
  upper_bound,             // where the model has it: U(x, k) >= R(x, a) + gamma U(x', k - 1), every a and draw
  lower_bound,             // where the model has it: L(x, k) <= R(x, a0) + gamma L(x', k - 1), a0 blind
};

constexpr const char* to_string(Conformance c) {
  switch (c) {
    case Conformance::ok: return "ok";
    case Conformance::bad_input: return "bad_input";
    case Conformance::num_actions: return "num_actions";
    case Conformance::discount: return "discount";
    case Conformance::repeatable: return "repeatable";
    case Conformance::step_matches_apply: return "step_matches_apply";
    case Conformance::max_abs_reward: return "max_abs_reward";
    case Conformance::state_only_reward: return "state_only_reward";
    case Conformance::observation_likelihood: return "observation_likelihood";
    case Conformance::batch_noises: return "batch_noises";
    case Conformance::batch_rewards: return "batch_rewards";
    case Conformance::successor_rewards: return "successor_rewards";
    case Conformance::likelihood_terms: return "likelihood_terms";
    case Conformance::seeded: return "seeded";
    case Conformance::upper_bound: return "upper_bound";
    case Conformance::lower_bound: return "lower_bound";
  }
  return "unknown";
}

struct ConformanceReport {
  static constexpr std::size_t kMessageSize = 192;

  Conformance failed = Conformance::ok;
  // Where the first failure was found; -1 when the check is not about one
  // state, action or draw (seed is meaningful when has_seed).
  int state = -1;  // index of the sampled state
  int action = -1;
  bool has_seed = false;
  std::uint64_t seed = 0;
  std::int64_t index = -1;  // draw index
  // Values compared before the end or the first failure: a report that is ok
  // with few comparisons checked little.
  std::uint64_t comparisons = 0;
  char message[kMessageSize] = {};  // NUL-terminated; "ok" when nothing failed

  bool ok() const { return failed == Conformance::ok; }
};

namespace detail {

// Appends text and integers to the report's message, truncating at its end
// (no printf: newlib's may allocate, and the kit runs on the MCU).
class MessageWriter {
 public:
  explicit MessageWriter(char (&buffer)[ConformanceReport::kMessageSize]) : buffer_(buffer) { buffer_[0] = '\0'; }

  MessageWriter& text(const char* s) {
    while (*s != '\0' && length_ + 1 < ConformanceReport::kMessageSize) buffer_[length_++] = *s++;
    buffer_[length_] = '\0';
    return *this;
  }

  MessageWriter& number(std::uint64_t v) {
    char digits[20];
    int n = 0;
    do {
      digits[n++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    char out[21];
    for (int k = 0; k < n; ++k) out[k] = digits[n - 1 - k];
    out[n] = '\0';
    return text(out);
  }

  MessageWriter& signed_number(std::int64_t v) {
    if (v < 0) {
      text("-");
      return number(static_cast<std::uint64_t>(-(v + 1)) + 1);
    }
    return number(static_cast<std::uint64_t>(v));
  }

 private:
  char (&buffer_)[ConformanceReport::kMessageSize];
  std::size_t length_ = 0;
};

}  // namespace detail

}  // namespace sextant::model
