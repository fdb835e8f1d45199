#pragma once
// What the firmware's telemetry says about its planning sessions: the time
// each one took on the planning clock (telemetry's plan_time_us), and, for
// the Cortex-M7 image under qemu's -icount, the instructions each one
// executed, with time estimates for real parts (docs/benchmarks.md, "The
// instruction budget on the Cortex-M7").
//
// The conversion: with `-icount shift=0` qemu advances its virtual clock by
// exactly 1 ns per guest instruction, and the image's planning clock is its
// 25 MHz board timer read in microseconds. One microsecond of planning time
// is therefore 1,000 instructions; each reading is truncated to the
// microsecond, so a session's count is exact to +-1,000 instructions.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "sextant/hal/telemetry.hpp"

namespace sextant::cli {

inline constexpr std::uint64_t kInstructionsPerUs = 1000;  // -icount shift=0: 2^0 ns per instruction
// The budget a planning cycle must fit: 100 ms at 600 MHz and one instruction per cycle.
inline constexpr std::uint64_t kInstructionBudget = 60'000'000;
// Instructions per clock cycle assumed for the estimates (docs/benchmarks.md says why).
inline constexpr double kIpcLow = 0.5;
inline constexpr double kIpcHigh = 1.0;

// The plan times (microseconds) of the cycles that planned (mode acting).
std::vector<std::uint64_t> plan_times_us(const std::vector<hal::StepRecord>& telemetry);

// The cycles whose planning session the deadline ended.
std::size_t deadline_sessions(const std::vector<hal::StepRecord>& telemetry);

// {"sessions", "median", "max", "deadline_reached"} of the plan times in
// microseconds (`deadline_reached`: of those sessions, how many the deadline ended).
nlohmann::json plan_time_json(const std::vector<std::uint64_t>& times_us, std::size_t deadline_reached);

// Instructions per planning session under -icount shift=0: {"sessions",
// "median", "max", "resolution", "budget", "max_within_budget",
// "ipc_range", "estimate_ms": {"400MHz": {"median": [lo, hi], "max": [lo, hi]},
// "600MHz": ...}, "note"}.
nlohmann::json instructions_json(const std::vector<std::uint64_t>& times_us);

}  // namespace sextant::cli
