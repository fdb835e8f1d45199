#pragma once
// The beacon application on the mission loop, as the firmware tests drive it
// on a test board: the MCU profile's full planner on a small tree (quick on
// qemu too) and a 32-particle filter, with a 3 s sensor timeout.
#include <cstdint>

#include <array>

#include "sextant/beacon/beacon_model.hpp"
#include "sextant/beacon/mission_adapter.hpp"
#include "sextant/firmware/mission_loop.hpp"
#include "sextant/hal/empty_hal.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_mcu.hpp"

namespace sextant::mission_test {

using firmware::MissionConfig;

using Planner = sparse::FullSparsePlanner<beacon::BeaconModel, sparse::McuProfile>;
using Board = hal::EmptyHal<beacon::BeaconReading>;
using Reading = beacon::SensorReading;

// The loop with its adapter: a test names the scenario (and the gate's
// thresholds) and gets a loop ready to start.
struct AdapterHolder {
  beacon::MissionAdapter adapter;
};
template <typename P, std::size_t N>
class AppOf : private AdapterHolder, public firmware::MissionLoop<beacon::MissionAdapter, P, N> {
 public:
  AppOf(const beacon::Scenario& scenario, const MissionConfig& config, P& planner, hal::Hal<beacon::BeaconReading> hal,
        const beacon::GateConfig& gate = beacon::GateConfig{})
      : AdapterHolder{beacon::MissionAdapter(scenario, gate)},
        firmware::MissionLoop<beacon::MissionAdapter, P, N>(adapter, config, planner, hal) {}
  // The filter's mean position.
  [[nodiscard]] std::array<double, 2> estimate() const {
    const beacon::Point2 m = beacon::MissionAdapter::mean(this->belief());
    return {m.x, m.y};
  }
};
using App = AppOf<Planner, 32>;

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
