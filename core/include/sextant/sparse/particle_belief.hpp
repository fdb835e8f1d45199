#pragma once
// A weighted particle set with a compile-time capacity (docs/algorithm.md section 6).
//
// Weights are kept as logarithms so that a long run of small likelihoods does
// not underflow; normalise() uses log-sum-exp and also fills the linear
// weights that rewards and picks need. When every weight has vanished (all
// log-weights -inf or NaN) the set is reset to equal weights and the caller is
// told (Status::numerical_failure): recovery is never silent.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "sextant/base/panic.hpp"
#include "sextant/base/random.hpp"
#include "sextant/base/status.hpp"

namespace sextant::sparse {

template <typename State, std::size_t N>
class ParticleBelief {
  static_assert(N > 0, "a particle belief needs room for one particle");

 public:
  static constexpr std::size_t capacity() { return N; }

  [[nodiscard]] std::size_t size() const { return size_; }

  // n particles, all equal to `x`, equally weighted.
  void assign_delta(const State& x, std::size_t n) {
    SEXTANT_CHECK(n > 0 && n <= N);
    size_ = n;
    for (std::size_t i = 0; i < n; ++i) states_[i] = x;
    set_uniform_weights();
  }
  // Equally weighted copies of `xs`.
  void assign(std::span<const State> xs) {
    SEXTANT_CHECK(!xs.empty() && xs.size() <= N);
    size_ = xs.size();
    for (std::size_t i = 0; i < size_; ++i) states_[i] = xs[i];
    set_uniform_weights();
  }
  // n particles, particle i = draw(i) (i of type std::size_t), equally
  // weighted: log-weights of 0, then normalise(), so that every sampled
  // belief gets the same weights bit for bit, however it is drawn.
  template <typename Draw>
  Status assign_drawn(std::size_t n, Draw&& draw) {
    set_size(n);
    for (std::size_t i = 0; i < n; ++i) {
      states_[i] = draw(i);
      log_weights_[i] = 0.0;
    }
    return normalise();
  }
  // Sets the size; states and log-weights are then written by the caller, who
  // calls normalise() before reading weights.
  void set_size(std::size_t n) {
    SEXTANT_CHECK(n > 0 && n <= N);
    size_ = n;
  }

  State& state(std::size_t i) { return states_[i]; }
  const State& state(std::size_t i) const { return states_[i]; }
  double log_weight(std::size_t i) const { return log_weights_[i]; }
  void set_log_weight(std::size_t i, double lw) { log_weights_[i] = lw; }
  // Normalised weight; valid after normalise() (or assign*/resample).
  double weight(std::size_t i) const { return weights_[i]; }
  std::span<const State> states() const { return {states_.data(), size_}; }

  // Makes the weights sum to one. ok, or numerical_failure after resetting to
  // equal weights when no weight is positive and finite.
  Status normalise() {
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < size_; ++i) {
      if (log_weights_[i] > top) top = log_weights_[i];  // NaN never compares greater
    }
    if (!std::isfinite(top)) {
      set_uniform_weights();
      return Status::numerical_failure;
    }
    double sum = 0.0;
    for (std::size_t i = 0; i < size_; ++i) {
      const double lw = log_weights_[i];
      const double w = std::isnan(lw) ? 0.0 : std::exp(lw - top);  // NaN -> weight 0
      weights_[i] = w;
      sum += w;
    }
    const double log_sum = std::log(sum);  // sum >= 1: the top particle contributes exp(0)
    const double inv_sum = 1.0 / sum;
    for (std::size_t i = 0; i < size_; ++i) {
      weights_[i] *= inv_sum;
      const double lw = log_weights_[i];
      log_weights_[i] = std::isnan(lw) ? -std::numeric_limits<double>::infinity() : lw - top - log_sum;
    }
    return Status::ok;
  }

  // Effective sample size 1 / sum w_i^2 of the normalised weights.
  [[nodiscard]] double effective_sample_size() const {
    double s = 0.0;
    for (std::size_t i = 0; i < size_; ++i) s += weights_[i] * weights_[i];
    return s > 0.0 ? 1.0 / s : 0.0;
  }

  // Systematic resampling (one uniform offset, n evenly spaced positions)
  // using draw `index` of `stream`: position k = offset + k / n goes to the
  // first particle whose cumulative weight exceeds it (the last particle
  // takes any beyond), and the extra copies fill the slots of the discarded
  // particles: the copies of particle i, in increasing i, into the empty
  // slots in increasing order, while the survivors stay in their slots.
  // No heap: three stack arrays of n entries.
  //
  // Written without data-dependent branches. The walk that advances the
  // particle while the position passes its cumulative weight, and the search
  // for the next empty slot, branch unpredictably at every step, and they
  // were most of the time of building a posterior. tests/core/
  // test_particle_belief.cpp checks the walk's result, slot for slot, on
  // many random weightings.
  void resample_systematic(const RandomStream& stream, std::uint32_t index) {
    const std::size_t n = size_;
    const double nd = static_cast<double>(n);
    const double offset = stream.uniform(index) / nd;
    std::array<double, N> position;
    for (std::size_t k = 0; k < n; ++k) position[k] = offset + static_cast<double>(k) / nd;
    // Positions and cumulative weights both increase, so position k goes to
    // the particle numbered by how many cumulative weights (of all but the
    // last particle) lie at or below it: the sum of passed[0..k], where
    // passed[m] counts the cumulative weights with exactly m positions below.
    std::array<std::uint32_t, N + 1> passed{};
    double cumulative = 0.0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      cumulative = i == 0 ? weights_[0] : cumulative + weights_[i];
      passed[positions_below(position, n, cumulative)] += 1;
    }
    std::array<std::uint32_t, N> source;
    std::uint32_t s = 0;
    for (std::size_t k = 0; k < n; ++k) {
      s += passed[k];
      source[k] = s;
    }
    // Copy counts, in the log-weight array (reset below).
    for (std::size_t i = 0; i < n; ++i) log_weights_[i] = 0.0;
    for (std::size_t k = 0; k < n; ++k) log_weights_[source[k]] += 1.0;
    // The empty slots in increasing order, in `passed` (read above).
    std::array<std::uint32_t, N + 1>& empty = passed;
    std::size_t holes = 0;
    for (std::size_t i = 0; i < n; ++i) {
      empty[holes] = static_cast<std::uint32_t>(i);
      holes += log_weights_[i] < 0.5 ? 1 : 0;  // counts are whole numbers
    }
    // A position after the first of its particle is an extra copy, and there
    // are as many extra copies as empty slots. Every position writes: into
    // the next empty slot (an extra fills it and moves on; any other write
    // there is overwritten by the extra that fills it) or, once all are
    // filled, into a spare. A particle with copies is never an empty slot,
    // so no source is overwritten.
    State spare{};
    std::size_t filled = 0;
    for (std::size_t k = 1; k < n; ++k) {
      State* target = filled < holes ? &states_[empty[filled]] : &spare;
      *target = states_[source[k]];
      filled += source[k] == source[k - 1] ? 1 : 0;
    }
    set_uniform_weights();
  }

  // Resamples when the effective sample size drops below half the particles.
  // Returns whether it did.
  bool resample_if_degenerate(const RandomStream& stream, std::uint32_t index) {
    if (effective_sample_size() >= 0.5 * static_cast<double>(size_)) return false;
    resample_systematic(stream, index);
    return true;
  }

 private:
  // How many of the n increasing positions lie below c (n for a NaN c, which
  // the walk of resample_systematic never passes). The positions are 1/n
  // apart, so (c - position[0]) n guesses the count; the two loops make it
  // exact.
  static std::size_t positions_below(const std::array<double, N>& position, std::size_t n, double c) {
    if (std::isnan(c)) return n;
    const double guess = (c - position[0]) * static_cast<double>(n);
    std::size_t m = 0;
    if (guess >= static_cast<double>(n)) {
      m = n;
    } else if (guess > 0.0) {
      m = static_cast<std::size_t>(guess) + 1;
      m = m > n ? n : m;
    }
    while (m > 0 && !(position[m - 1] < c)) --m;
    while (m < n && position[m] < c) ++m;
    return m;
  }

  void set_uniform_weights() {
    const double lw = -std::log(static_cast<double>(size_));
    const double w = 1.0 / static_cast<double>(size_);
    for (std::size_t i = 0; i < size_; ++i) {
      log_weights_[i] = lw;
      weights_[i] = w;
    }
  }

  std::array<State, N> states_{};
  std::array<double, N> log_weights_{};
  std::array<double, N> weights_{};
  std::size_t size_ = 0;
};

}  // namespace sextant::sparse
