#pragma once
// The beacon application's firmware profiles: which planner runs, over which
// capacities, with which settings. The images choose one by the CMake cache
// variable SEXTANT_FIRMWARE_PROFILE (each preset sets it; docs/targets.md).
// Every image runs the MCU profile by default, so that the same seed gives the
// same actions on x86 (`sextant run --profile mcu`), aarch64 and the Cortex-M7.
#include <cstddef>

#include "sextant/beacon/beacon_model.hpp"
#include "sextant/beacon/mission_adapter.hpp"
#include "sextant/beacon/mission_limits.hpp"
#include "sextant/firmware/mission_config.hpp"
#include "sextant/firmware/profile.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_default.hpp"
#include "sextant/sparse/profile_mcu.hpp"

namespace sextant::beacon {

// What a firmware image holds of the application: the built-in default
// scenario and the adapter over it (a board's main defines one statically).
// A mission uploaded over the link replaces the built-in one at the next
// start (firmware/link_runner.hpp); each profile names how many beacons,
// obstacles and actions its image takes (kMissionCapacity).
struct BeaconImage {
  Scenario scenario = default_scenario();
  MissionAdapter adapter{scenario};
};

// MCU: 50 filter particles (the host default's), the adaptive planner with
// depth 3, C = 11 and N = 28 in the tree (McuProfile capacities: N <= 32,
// C <= 16, depth <= 3): the setting of the sweep in docs/benchmarks.md that
// decides as well as the host default within the M7's instruction budget
// (at most 40 M instructions a session of the 60 M).
struct McuFirmware {
  using Adapter = MissionAdapter;
  using Image = BeaconImage;
  using Profile = sparse::McuProfile;
  using Planner = sparse::AdaptiveSparsePlanner<BeaconModel, Profile>;
  // Room for the host's filter (50 particles in `sextant run`, 100 in
  // DefaultFirmware) at 32 bytes a particle. The planner's capacity stays
  // McuProfile's 32: its workspace holds a particle set at every depth, and
  // 100 there would take it from 236 KB to 260 KB of the 512 KiB.
  static constexpr std::size_t kMaxFilterParticles = 100;
  static constexpr const char* kName = "mcu";
  // The MCU holds fewer beacons and obstacles than the application allows:
  // every obstacle is a term of each of the planner's reward evaluations and
  // every beacon one of each likelihood's nearest-beacon search, on a core
  // that plans within the cycle's budget.
  static constexpr MissionCapacity kMissionCapacity{4, 8, 4};

  static constexpr firmware::MissionConfig config() {
    firmware::MissionConfig c;
    c.filter_particles = 50;
    c.planner.depth = 3;
    c.planner.obs_samples = 11;
    c.planner.particles = 28;
    c.planner.max_iterations = 50;
    return c;
  }
};
static_assert(firmware::settings_fit<McuFirmware>());
static_assert(fits_types(McuFirmware::kMissionCapacity) &&
                  McuFirmware::kMissionCapacity.actions <= static_cast<std::size_t>(McuFirmware::Profile::kMaxActions),
              "kMissionCapacity: within the mission's types and the planner's actions");
static_assert(firmware::TakesMissions<McuFirmware>);

// For choosing the MCU's settings by measurement (docs/benchmarks.md, "The
// instruction budget on the Cortex-M7"): the mcu profile with the planner's
// depth, C and tree N, the filter's particles, the iteration budget and the
// leaf expectation taken from the build (the CMake cache variables
// SEXTANT_MCU_SWEEP_*, apps/beacon/CMakeLists.txt; by default the mcu
// profile's). Same capacities, so the same RAM; an image built with
// SEXTANT_FIRMWARE_PROFILE=mcu-sweep flies it.
#ifndef SEXTANT_MCU_SWEEP_DEPTH
#define SEXTANT_MCU_SWEEP_DEPTH 3
#endif
#ifndef SEXTANT_MCU_SWEEP_OBS_SAMPLES
#define SEXTANT_MCU_SWEEP_OBS_SAMPLES 11
#endif
#ifndef SEXTANT_MCU_SWEEP_PARTICLES
#define SEXTANT_MCU_SWEEP_PARTICLES 28
#endif
#ifndef SEXTANT_MCU_SWEEP_FILTER_PARTICLES
#define SEXTANT_MCU_SWEEP_FILTER_PARTICLES 50
#endif
#ifndef SEXTANT_MCU_SWEEP_ITERATIONS
#define SEXTANT_MCU_SWEEP_ITERATIONS 50
#endif
#ifndef SEXTANT_MCU_SWEEP_LEAF_EXPECTATION
#define SEXTANT_MCU_SWEEP_LEAF_EXPECTATION 0
#endif
struct McuSweepFirmware : McuFirmware {
  static constexpr const char* kName = "mcu-sweep";
  static constexpr firmware::MissionConfig config() {
    firmware::MissionConfig c = McuFirmware::config();
    c.planner.depth = SEXTANT_MCU_SWEEP_DEPTH;
    c.planner.obs_samples = SEXTANT_MCU_SWEEP_OBS_SAMPLES;
    c.planner.particles = SEXTANT_MCU_SWEEP_PARTICLES;
    c.filter_particles = SEXTANT_MCU_SWEEP_FILTER_PARTICLES;
    c.planner.max_iterations = SEXTANT_MCU_SWEEP_ITERATIONS;
    c.planner.leaf_expectation = SEXTANT_MCU_SWEEP_LEAF_EXPECTATION != 0;
    return c;
  }
};
static_assert(firmware::settings_fit<McuSweepFirmware>(),
              "SEXTANT_MCU_SWEEP_*: beyond the capacities (depth <= 3, C <= 16, N <= 32, filter <= 100, "
              "iterations <= 200)");

// Host / onboard computer: 100 filter particles, depth 3, C = 10, N = 20.
struct DefaultFirmware {
  using Adapter = MissionAdapter;
  using Image = BeaconImage;
  using Profile = sparse::DefaultProfile;
  using Planner = sparse::AdaptiveSparsePlanner<BeaconModel, Profile>;
  static constexpr std::size_t kMaxFilterParticles = firmware::kMaxFilterParticles<Profile>;
  static constexpr const char* kName = "default";
  static constexpr MissionCapacity kMissionCapacity{kMaxBeacons, kMaxObstacles, kMaxActions};

  static constexpr firmware::MissionConfig config() {
    firmware::MissionConfig c;
    c.filter_particles = 100;
    c.planner.depth = 3;
    c.planner.obs_samples = 10;
    c.planner.particles = 20;
    c.planner.max_iterations = 200;
    return c;
  }
};
static_assert(firmware::settings_fit<DefaultFirmware>());
static_assert(fits_types(DefaultFirmware::kMissionCapacity) &&
                  DefaultFirmware::kMissionCapacity.actions <=
                      static_cast<std::size_t>(DefaultFirmware::Profile::kMaxActions),
              "kMissionCapacity: within the mission's types and the planner's actions");
static_assert(firmware::TakesMissions<DefaultFirmware>);

}  // namespace sextant::beacon
