#pragma once
// A firmware profile: what one image runs. An application defines one per
// build profile (apps/<name>/include/.../firmware_profiles.hpp):
//   using Adapter = ...;   its mission adapter (firmware/mission_adapter.hpp)
//   using Profile = ...;   the planner capacities (sparse/profile_*.hpp)
//   using Planner = ...;   the planner type, over Adapter::Model and Profile
//   static constexpr const char* kName;
//   static constexpr std::size_t kMaxFilterParticles;  the filter's capacity
//   static constexpr MissionConfig config();  the run-time settings
// The filter's capacity is by default the profile's particle capacity
// (kMaxFilterParticles<Profile>); a profile may give its filter more, since
// the planner draws its tree's N particles from the filter's and a filter
// particle costs a few bytes where a planner particle is held at every depth.
// settings_fit<Firmware>() checks at compile time that the settings fit the
// capacities: on a board a misfit would only show as a planner refusing every
// step.
#include <concepts>
#include <cstddef>

#include "sextant/firmware/mission_adapter.hpp"
#include "sextant/firmware/mission_config.hpp"

namespace sextant::firmware {

template <typename F>
concept FirmwareProfile = requires {
  typename F::Adapter;
  typename F::Profile;
  typename F::Planner;
  requires MissionAdapter<typename F::Adapter>;
  { F::kName } -> std::convertible_to<const char*>;
  { F::config() } -> std::same_as<MissionConfig>;
  { F::kMaxFilterParticles } -> std::convertible_to<std::size_t>;
};

// The filter's capacity of a firmware profile over capacities `Profile`, unless it says otherwise.
template <typename Profile>
inline constexpr std::size_t kMaxFilterParticles = Profile::kMaxParticles;

template <FirmwareProfile Firmware>
constexpr bool settings_fit() {
  using Profile = typename Firmware::Profile;
  constexpr MissionConfig kSettings = Firmware::config();
  if constexpr (requires { Firmware::Adapter::kMaxActions; }) {
    static_assert(Firmware::Adapter::kMaxActions <= Profile::kMaxActions,
                  "kMaxActions: the application's actions must fit the profile");
  }
  static_assert(Firmware::kMaxFilterParticles >= 1, "kMaxFilterParticles: at least one particle");
  static_assert(kSettings.filter_particles >= 1 &&
                    static_cast<std::size_t>(kSettings.filter_particles) <= Firmware::kMaxFilterParticles,
                "filter_particles: at most kMaxFilterParticles");
  static_assert(kSettings.planner.particles >= 1 &&
                    static_cast<std::size_t>(kSettings.planner.particles) <= Profile::kMaxParticles,
                "planner.particles: at most the profile's kMaxParticles");
  static_assert(kSettings.planner.obs_samples >= 1 && kSettings.planner.obs_samples <= Profile::kMaxObsSamples,
                "planner.obs_samples: at most the profile's kMaxObsSamples");
  static_assert(kSettings.planner.depth >= 1 && kSettings.planner.depth <= Profile::kMaxDepth,
                "planner.depth: at most the profile's kMaxDepth");
  static_assert(kSettings.planner.stored_depth <= Profile::kMaxStoredDepth,
                "planner.stored_depth: at most the profile's kMaxStoredDepth");
  static_assert(kSettings.planner.max_iterations <= Profile::kMaxIterations,
                "planner.max_iterations: at most the profile's kMaxIterations");
  return true;
}

}  // namespace sextant::firmware
