#pragma once
// The mission loop's settings: the sensor-loss policy, the planner's per-cycle
// budget and parameters, the filter's particle count. Plain values so that a
// board can keep them in flash and the host can set them from a scenario.
// What is specific to one application (its reading gate's thresholds) lives
// in that application's adapter.
#include <cstdint>

#include "sextant/base/status.hpp"
#include "sextant/sparse/sparse_types.hpp"

namespace sextant::firmware {

struct MissionConfig {
  // No valid reading for this long: hold still and say so; resume when they return.
  std::uint64_t sensor_timeout_us = 3'000'000;
  // Planning deadline per cycle, on the board's clock.
  std::uint64_t plan_budget_us = 500'000;
  // The planner's run-time parameters (within the profile's capacities).
  // (Which planner runs is the firmware's planner type, fixed at compile
  // time: an image holds the workspace of one planner only.)
  sparse::SparseParams planner{};
  // Particles of the robot's filter (<= the loop's capacity).
  int filter_particles = 32;
};

// invalid_argument when a setting is out of range (zero timeout or budget, no particles).
Status validate(const MissionConfig& config);

}  // namespace sextant::firmware
