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
  // using draw `index` of `stream`. In place, no scratch buffer: the copy
  // counts are kept in the (soon to be reset) log-weight array, survivors stay
  // in their slots and extra copies fill the slots of the discarded particles.
  void resample_systematic(const RandomStream& stream, std::uint32_t index) {
    const double n = static_cast<double>(size_);
    const double offset = stream.uniform(index) / n;
    std::size_t source = 0;
    double cumulative = weights_[0];
    for (std::size_t i = 0; i < size_; ++i) log_weights_[i] = 0.0;
    for (std::size_t k = 0; k < size_; ++k) {
      const double position = offset + static_cast<double>(k) / n;
      while (position >= cumulative && source + 1 < size_) cumulative += weights_[++source];
      log_weights_[source] += 1.0;
    }
    std::size_t hole = 0;
    for (std::size_t i = 0; i < size_; ++i) {
      while (log_weights_[i] > 1.5) {  // a count above one: copy into a discarded slot
        while (log_weights_[hole] > 0.5) ++hole;
        states_[hole] = states_[i];
        log_weights_[hole] = 1.0;
        log_weights_[i] -= 1.0;
      }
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
