#pragma once
// A discrete POMDP behind the generative interface (model::GenerativeModel,
// State = Observation = int). Rows are sampled in O(1) with Walker/Vose alias
// tables: one Philox block gives the column (Lemire's multiply-shift on 32
// bits) and the coin (32 bits against a fixed-point threshold), so a draw is
// exact to 2^-32 whatever the row length. That is what makes the paper's
// Experiment 2 (|X| = 1000, |Z| = 2000) cheap per sample.
//
// Storage is the caller's (core never allocates): alias entries for every
// transition and observation row and the log observation table, sized by
// TabularGenerative::Sizes.
#include <cstddef>
#include <cstdint>
#include <span>

#include "sextant/base/random.hpp"
#include "sextant/base/status.hpp"
#include "sextant/pomdp/tabular_pomdp.hpp"
#include "sextant/sparse/draws.hpp"

namespace sextant {

struct AliasEntry {
  std::uint32_t threshold = 0;  // keep the column when the coin < threshold (0xFFFFFFFF: always)
  std::uint32_t alias = 0;
};

class TabularGenerative {
 public:
  using State = int;
  using Observation = int;
  using Noise = philox::Block;  // one block: 32 bits for the column, 32 for the coin

  struct Sizes {
    std::size_t alias_entries = 0;    // A*S*S + A*S*Z
    std::size_t log_observation = 0;  // A*S*Z
    std::size_t scratch_indices = 0;  // max(S, Z)
    std::size_t scratch_values = 0;   // max(S, Z)
  };
  static Sizes sizes(const TabularPomdp& model);

  // Builds the tables in the given storage (each at least as large as sizes()).
  // invalid_argument when the model fails validate() or a span is too small.
  Status build(const TabularPomdp& model, std::span<AliasEntry> alias, std::span<double> log_observation,
               std::span<std::uint32_t> scratch_indices, std::span<double> scratch_values);

  int num_actions() const { return model_.num_actions; }
  double discount() const { return model_.discount; }
  bool state_only_reward() const { return state_only_; }
  double max_abs_reward() const { return max_abs_reward_; }
  const TabularPomdp& pomdp() const { return model_; }

  Noise draw_noise(const RandomStream& stream, std::uint32_t index) const { return stream.block(index); }
  void draw_noises(const RandomStream& stream, std::size_t n, Noise* out) const {
    sparse::philox_blocks(stream, n, out);
  }
  State apply(State s, int a, const Noise& n) const { return sample_row(transition_alias(a, s), model_.num_states, n); }
  State step(State s, int a, const RandomStream& stream, std::uint32_t index) const {
    return apply(s, a, stream.block(index));
  }
  Observation sample_observation(State s_next, int a, const RandomStream& stream, std::uint32_t index) const {
    return sample_row(observation_alias(a, s_next), model_.num_observations, stream.block(index));
  }
  // Stored by (a, z) rows of S entries: a child reweights its N particles
  // for one observation, so its lookups fall in one row (8 KB at |X| = 1000)
  // instead of N rows of the (a, s') order (32 MB apart in all at |Z| = 2000).
  double log_observation(Observation z, State s_next, int a) const {
    return log_observation_[(static_cast<std::size_t>(a) * model_.num_observations + static_cast<std::size_t>(z)) *
                                model_.num_states +
                            static_cast<std::size_t>(s_next)];
  }
  double reward(State s, int a) const { return model_.R(s, a); }

 private:
  const AliasEntry* transition_alias(int a, int s) const {
    return alias_.data() + (static_cast<std::size_t>(a) * model_.num_states + s) * model_.num_states;
  }
  const AliasEntry* observation_alias(int a, int s) const {
    return alias_.data() + observation_offset_ +
           (static_cast<std::size_t>(a) * model_.num_states + s) * model_.num_observations;
  }
  static int sample_row(const AliasEntry* row, int n, const philox::Block& b) {
    const auto column =
        static_cast<std::uint32_t>((static_cast<std::uint64_t>(b[0]) * static_cast<std::uint32_t>(n)) >> 32);
    const AliasEntry& e = row[column];
    return static_cast<int>(b[1] < e.threshold || e.threshold == 0xFFFFFFFFu ? column : e.alias);
  }

  TabularPomdp model_{};
  std::span<const AliasEntry> alias_;
  std::span<const double> log_observation_;
  std::size_t observation_offset_ = 0;
  bool state_only_ = false;
  double max_abs_reward_ = 0.0;
};

// Vose's alias method for one row of probabilities (summing to ~1) into `out`.
void build_alias_row(std::span<const double> probabilities, std::span<AliasEntry> out,
                     std::span<std::uint32_t> scratch_indices, std::span<double> scratch_values);

}  // namespace sextant
