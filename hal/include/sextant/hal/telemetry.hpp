#pragma once
// Telemetry: one structured record per control cycle, and short log lines.
// Records are plain fixed-size values so that a board can send them over a
// link or print them without allocating. What the belief summary holds is the
// application's choice (a position estimate and its spread, a probability).
#include <array>
#include <cstddef>
#include <cstdint>

#include "sextant/base/status.hpp"

namespace sextant::hal {

enum class LoopMode : std::uint8_t {
  acting = 0,   // readings arrive, the filter follows, the planner acts
  holding = 1,  // no valid reading for too long: holding still, saying so
  done = 2,     // the application's goal test holds: holding still, done
};

constexpr const char* to_string(LoopMode m) {
  switch (m) {
    case LoopMode::acting: return "acting";
    case LoopMode::holding: return "holding";
    case LoopMode::done: return "done";
  }
  return "unknown";
}

inline constexpr std::size_t kSummarySize = 4;

struct StepRecord {
  std::uint32_t step = 0;
  std::uint64_t time_us = 0;
  LoopMode mode = LoopMode::acting;
  std::uint32_t action = 0;                    // the action commanded (meaningless while holding)
  bool acted = false;                          // false: the actuator was told to hold
  std::array<double, kSummarySize> summary{};  // the application's belief summary
  std::uint32_t readings_accepted = 0;         // totals since the loop started
  std::uint32_t readings_rejected = 0;
  Status plan_status = Status::ok;
  std::uint64_t plan_time_us = 0;  // time spent planning this cycle, on the clock the planning deadline runs on
};

enum class LogLevel : std::uint8_t { info = 0, warning = 1, error = 2 };

class Telemetry {
 public:
  virtual ~Telemetry() = default;
  virtual void record(const StepRecord& record) = 0;
  // A short NUL-terminated line; boards may truncate it.
  virtual void log(LogLevel level, const char* message) = 0;
};

}  // namespace sextant::hal
