#pragma once
// The build profiles of the mission application: the capacities (compile
// time) and the run-time settings that go with them. The firmware images
// (every board) run the MCU profile, so that the same seed gives the same
// actions on x86 (`sextant run --profile mcu`), aarch64 and the Cortex-M7.
#include <cstddef>

#include "sextant/beacon/beacon_model.hpp"
#include "sextant/firmware/mission_config.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_default.hpp"
#include "sextant/sparse/profile_mcu.hpp"

namespace sextant::firmware {

// A firmware profile's settings must fit its capacities (checked at compile
// time: on a board a misfit would only show as a planner refusing every step).
template <typename Firmware>
constexpr bool settings_fit() {
  using Profile = typename Firmware::Profile;
  constexpr MissionConfig c = Firmware::config();
  static_assert(beacon::kMaxActions <= static_cast<std::size_t>(Profile::kMaxActions),
                "kMaxActions: the beacon model's actions (beacon::kMaxActions) must fit the profile");
  static_assert(c.filter_particles >= 1 && static_cast<std::size_t>(c.filter_particles) <= Firmware::kFilterCapacity,
                "filter_particles: at most kFilterCapacity");
  static_assert(c.planner.particles >= 1 && static_cast<std::size_t>(c.planner.particles) <= Profile::kMaxParticles,
                "planner.particles: at most the profile's kMaxParticles");
  static_assert(c.planner.obs_samples >= 1 && c.planner.obs_samples <= Profile::kMaxObsSamples,
                "planner.obs_samples: at most the profile's kMaxObsSamples");
  static_assert(c.planner.depth >= 1 && c.planner.depth <= Profile::kMaxDepth,
                "planner.depth: at most the profile's kMaxDepth");
  static_assert(c.planner.stored_depth <= Profile::kMaxStoredDepth,
                "planner.stored_depth: at most the profile's kMaxStoredDepth");
  return true;
}

// MCU: 32 filter particles, the adaptive planner with depth 2, C = 8 and
// N = 16 in the tree (McuProfile capacities: N <= 32, C <= 16, depth <= 3).
struct McuFirmware {
  using Profile = sparse::McuProfile;
  using Planner = sparse::AdaptiveSparsePlanner<beacon::BeaconModel, Profile>;
  static constexpr std::size_t kFilterCapacity = 32;
  static constexpr const char* kName = "mcu";

  static constexpr MissionConfig config() {
    MissionConfig c;
    c.filter_particles = 32;
    c.planner.depth = 2;
    c.planner.obs_samples = 8;
    c.planner.particles = 16;
    c.planner.max_iterations = 50;
    return c;
  }
};
static_assert(settings_fit<McuFirmware>());

// Host / onboard computer: 100 filter particles, depth 3, C = 10, N = 20.
struct DefaultFirmware {
  using Profile = sparse::DefaultProfile;
  using Planner = sparse::AdaptiveSparsePlanner<beacon::BeaconModel, Profile>;
  static constexpr std::size_t kFilterCapacity = 100;
  static constexpr const char* kName = "default";

  static constexpr MissionConfig config() {
    MissionConfig c;
    c.filter_particles = 100;
    c.planner.depth = 3;
    c.planner.obs_samples = 10;
    c.planner.particles = 20;
    c.planner.max_iterations = 200;
    return c;
  }
};
static_assert(settings_fit<DefaultFirmware>());

}  // namespace sextant::firmware
