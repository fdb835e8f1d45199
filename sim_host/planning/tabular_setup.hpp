#pragma once
// Host-side set-up of a discrete POMDP for the particle planners: the storage
// TabularGenerative needs (alias tables, log-observation table, scratch),
// allocated once before planning, and a root particle set drawn from b0.
// One place for what `sextant plan --pomdp` and `sextant bench sparse` share.
#include <cstdint>
#include <vector>

#include "sextant/pomdp/tabular_generative.hpp"
#include "sextant/sparse/particle_belief.hpp"

namespace sextant::planning {

// Owns the tables the model points into; keep it alive while planning.
class TabularModelStorage {
 public:
  TabularModelStorage() = default;
  TabularModelStorage(const TabularModelStorage&) = delete;  // the model points into these tables
  TabularModelStorage& operator=(const TabularModelStorage&) = delete;

  // Sizes the tables for `pomdp` and builds the model; false if the POMDP fails validation.
  bool build(const TabularPomdp& pomdp);
  const TabularGenerative& model() const { return model_; }

 private:
  std::vector<AliasEntry> alias_;
  std::vector<double> log_obs_, scratch_values_;
  std::vector<std::uint32_t> scratch_indices_;
  TabularGenerative model_;
};

// n equally weighted states drawn from the POMDP's b0 by inverse CDF
// (stream (seed, 0xB0, filter): reproducible for a seed).
template <std::size_t Capacity>
void sample_root_from_b0(const TabularPomdp& pomdp, int n, std::uint64_t seed,
                         sparse::ParticleBelief<int, Capacity>& root) {
  root.set_size(static_cast<std::size_t>(n));
  const RandomStream draw(seed, 0xB0ull, Purpose::filter);
  for (int i = 0; i < n; ++i) {
    const double u = draw.uniform(static_cast<std::uint32_t>(i));
    double c = 0.0;
    int s = 0;
    for (; s < pomdp.num_states - 1; ++s) {
      c += pomdp.initial_belief[static_cast<std::size_t>(s)];
      if (u < c) break;
    }
    root.state(static_cast<std::size_t>(i)) = s;
    root.set_log_weight(static_cast<std::size_t>(i), 0.0);
  }
  (void)root.normalise();
}

}  // namespace sextant::planning
