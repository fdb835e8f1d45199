#include "plan_instructions.hpp"

#include <algorithm>
#include <string>

#include "bench_stats.hpp"

namespace sextant::cli {
namespace {

std::vector<double> as_doubles(const std::vector<std::uint64_t>& v) { return {v.begin(), v.end()}; }

// Milliseconds for `instructions` at `mhz`: [at the high IPC, at the low IPC].
nlohmann::json estimate_ms(double instructions, double mhz) {
  const double per_ms = mhz * 1000.0;  // clock cycles per millisecond
  return nlohmann::json::array({instructions / (kIpcHigh * per_ms), instructions / (kIpcLow * per_ms)});
}

}  // namespace

std::vector<std::uint64_t> plan_times_us(const std::vector<hal::StepRecord>& telemetry) {
  std::vector<std::uint64_t> out;
  for (const hal::StepRecord& r : telemetry) {
    if (r.mode == hal::LoopMode::acting) out.push_back(r.plan_time_us);
  }
  return out;
}

std::size_t deadline_sessions(const std::vector<hal::StepRecord>& telemetry) {
  std::size_t n = 0;
  for (const hal::StepRecord& r : telemetry) {
    if (r.mode == hal::LoopMode::acting && r.plan_status == Status::deadline_reached) ++n;
  }
  return n;
}

nlohmann::json plan_time_json(const std::vector<std::uint64_t>& times_us, std::size_t deadline_reached) {
  const std::uint64_t max = times_us.empty() ? 0 : *std::max_element(times_us.begin(), times_us.end());
  return {{"sessions", times_us.size()},
          {"median", median(as_doubles(times_us))},
          {"max", max},
          {"deadline_reached", deadline_reached}};
}

nlohmann::json instructions_json(const std::vector<std::uint64_t>& times_us) {
  std::vector<double> instructions;
  instructions.reserve(times_us.size());
  for (const std::uint64_t us : times_us) instructions.push_back(static_cast<double>(us * kInstructionsPerUs));
  const double med = median(instructions);
  const double max = instructions.empty() ? 0.0 : *std::max_element(instructions.begin(), instructions.end());
  nlohmann::json estimates;
  for (const double mhz : {400.0, 600.0}) {
    estimates[std::to_string(static_cast<int>(mhz)) + "MHz"] = {{"median", estimate_ms(med, mhz)},
                                                                {"max", estimate_ms(max, mhz)}};
  }
  return {{"sessions", instructions.size()},
          {"median", med},
          {"max", max},
          {"resolution", kInstructionsPerUs},
          {"budget", kInstructionBudget},
          {"max_within_budget", max <= static_cast<double>(kInstructionBudget)},
          {"ipc_range", {kIpcLow, kIpcHigh}},
          {"estimate_ms", estimates},
          {"note",
           "instructions counted by qemu -icount shift=0 (1 ns of virtual time per instruction) on the image's "
           "board timer; the times are estimates for a Cortex-M7 at the stated IPC range, which a measurement "
           "on real silicon would replace"}};
}

}  // namespace sextant::cli
