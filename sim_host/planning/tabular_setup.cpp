#include "planning/tabular_setup.hpp"

namespace sextant::planning {

bool TabularModelStorage::build(const TabularPomdp& pomdp) {
  const TabularGenerative::Sizes sizes = TabularGenerative::sizes(pomdp);
  alias_.assign(sizes.alias_entries, AliasEntry{});
  log_obs_.assign(sizes.log_observation, 0.0);
  scratch_values_.assign(sizes.scratch_values, 0.0);
  scratch_indices_.assign(sizes.scratch_indices, 0u);
  return model_.build(pomdp, alias_, log_obs_, scratch_indices_, scratch_values_) == Status::ok;
}

}  // namespace sextant::planning
