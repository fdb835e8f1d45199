#pragma once
// The mission application the firmware tests drive on a test board: the MCU
// profile's full planner on a small tree (quick on qemu too) and a 32-particle
// filter, with a 3 s sensor timeout.
#include <cstdint>

#include "sextant/beacon/beacon_model.hpp"
#include "sextant/firmware/mission.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_mcu.hpp"

namespace sextant::mission_test {

using firmware::MissionApp;
using firmware::MissionConfig;

using Planner = sparse::FullSparsePlanner<beacon::BeaconModel, sparse::McuProfile>;
using App = MissionApp<Planner, 32>;

inline constexpr std::uint64_t kSecond = 1'000'000;

inline MissionConfig small_config() {
  MissionConfig c;
  c.planner.depth = 2;
  c.planner.obs_samples = 4;
  c.planner.particles = 16;
  c.filter_particles = 32;
  c.sensor_timeout_us = 3 * kSecond;
  return c;
}

// One planner for the whole binary: its workspace is static, not on the stack.
inline Planner& planner() {
  static Planner p;
  return p;
}

}  // namespace sextant::mission_test
