#pragma once
// Host-side set-up of a discrete POMDP for the particle planners: the storage
// TabularGenerative needs (alias tables, log-observation table, scratch),
// allocated once before planning. One place for what `sextant plan --pomdp`
// and `sextant bench sparse` share (their root comes from
// sextant/pomdp/sample_b0.hpp).
#include <cstdint>
#include <vector>

#include "sextant/pomdp/tabular_generative.hpp"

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

}  // namespace sextant::planning
