#include "io/pomdp_file.hpp"

namespace sextant::io {

TabularPomdp PomdpTables::view() const {
  return TabularPomdp{num_states, num_actions, num_observations, discount,
                      transition, observation, reward,           initial_belief};
}

namespace {
std::string label(const std::vector<std::string>& names, int i) {
  if (i >= 0 && static_cast<std::size_t>(i) < names.size()) return names[static_cast<std::size_t>(i)];
  return std::to_string(i);
}
}  // namespace

std::string PomdpTables::state_label(int s) const { return label(state_names, s); }
std::string PomdpTables::action_label(int a) const { return label(action_names, a); }
std::string PomdpTables::observation_label(int z) const { return label(observation_names, z); }

}  // namespace sextant::io
