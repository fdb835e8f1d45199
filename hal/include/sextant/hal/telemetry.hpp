#pragma once
// Telemetry: one structured record per mission step, and short log lines.
// Records are plain fixed-size values so that a board can send them over a
// link or print them without allocating.
#include <array>
#include <cstdint>

#include "sextant/base/status.hpp"

namespace sextant::hal {

enum class MissionMode : std::uint8_t {
  tracking = 0,  // readings arrive, the filter follows, the planner acts
  holding = 1,   // no valid reading for too long: holding still, saying so
  goal = 2,      // the estimate is at the goal: holding still, done
};

constexpr const char* to_string(MissionMode m) {
  switch (m) {
    case MissionMode::tracking: return "tracking";
    case MissionMode::holding: return "holding";
    case MissionMode::goal: return "goal";
  }
  return "unknown";
}

struct TelemetryRecord {
  std::uint32_t step = 0;
  std::uint64_t time_us = 0;
  MissionMode mode = MissionMode::tracking;
  std::uint32_t action = 0;                // the action commanded (meaningless while holding)
  bool acted = false;                      // false: the drive was told to hold
  std::array<double, 2> estimate{};        // the filter's mean position
  double spread = 0.0;                     // RMS distance of the particles from the mean
  std::uint32_t readings_accepted = 0;     // totals since the mission started
  std::uint32_t readings_rejected = 0;
  Status plan_status = Status::ok;
  std::uint64_t plan_time_us = 0;          // clock time spent planning this step
};

enum class LogLevel : std::uint8_t { info = 0, warning = 1, error = 2 };

class Telemetry {
 public:
  virtual ~Telemetry() = default;
  virtual void record(const TelemetryRecord& record) = 0;
  // A short NUL-terminated line; boards may truncate it.
  virtual void log(LogLevel level, const char* message) = 0;
};

}  // namespace sextant::hal
