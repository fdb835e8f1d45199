#pragma once
// The mission application's settings: the reading gate and sensor-loss
// policy, the planner's per-step budget and parameters. Plain values so that
// a board can keep them in flash and the host can set them from a scenario.
#include <cstdint>

#include "sextant/base/status.hpp"
#include "sextant/sparse/sparse_types.hpp"

namespace sextant::firmware {

struct GateConfig {
  // A reading whose coordinates exceed this (metres) cannot be physical.
  double max_abs_measurement = 100.0;
  // Reject when the normalised innovation squared nu' S^-1 nu exceeds this
  // (chi-square, 2 degrees of freedom: P(> 16) = 3.4e-4 for a consistent filter).
  double innovation_chi2 = 16.0;
  // While holding after a sensor loss the belief may lag: accept more.
  double holding_innovation_chi2 = 64.0;
  // Readings older than this when they arrive are stale (delayed); newer than
  // the clock, or older than the last accepted one, are out of order.
  std::uint64_t max_age_us = 500'000;
};

struct MissionConfig {
  GateConfig gate;
  // No valid reading for this long: hold still and say so; resume when they return.
  std::uint64_t sensor_timeout_us = 3'000'000;
  // Planning deadline per step, on the board's clock.
  std::uint64_t plan_budget_us = 500'000;
  // The planner's run-time parameters (within the profile's capacities).
  // (Which planner runs is the firmware's planner type, fixed at compile
  // time: an image holds the workspace of one planner only.)
  sparse::SparseParams planner{};
  // Particles of the robot's filter (<= the app's capacity).
  int filter_particles = 32;
};

// invalid_argument when a setting is out of range (NaN, negative, zero timeout).
Status validate(const MissionConfig& config);

}  // namespace sextant::firmware
