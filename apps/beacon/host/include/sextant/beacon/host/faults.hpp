#pragma once
// Fault injection for the simulated beacon sensor: what the world's clean
// reading becomes before the firmware sees it. Set from the scenario's
// "faults" object or from the command line (--dropout, --outliers, ...).
// Every decision is a draw from (seed, Purpose::world) with its own key, so a
// run is reproducible and the faults do not disturb the world's other draws.
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "sextant/beacon/reading_gate.hpp"

namespace sextant::beacon::host {

struct FaultConfig {
  double dropout = 0.0;           // P(the reading is lost)
  double outlier = 0.0;           // P(the reading is displaced by outlier_distance, random direction)
  double outlier_distance = 3.0;  // metres
  double nan = 0.0;               // P(the coordinates are NaN)
  double stuck = 0.0;             // P(the sensor repeats its previous report, bit for bit)
  double delay = 0.0;             // P(the reading of delay_steps cycles ago arrives instead)
  int delay_steps = 2;
};

// Reads a scenario's "faults" object: every key optional, unknown keys and
// values out of range rejected with cli::InputError("SOURCE: faults.KEY: expected ...").
FaultConfig faults_from_json(const nlohmann::json& faults, const std::string& source);
nlohmann::json faults_to_json(const FaultConfig& config);
// Throws cli::InputError naming `where` for a probability outside [0, 1] etc.
void validate_faults(const FaultConfig& config, const std::string& where);

// Overrides (the command line's --dropout, --outliers, --nan, --stuck,
// --delay, --delay-steps): each replaces the scenario's value when given.
struct FaultFlags {
  std::optional<double> dropout, outlier, nan, stuck, delay;
  std::optional<int> delay_steps;
};
// The scenario's faults with the flags applied (validated; InputError names "command line").
FaultConfig apply_fault_flags(FaultConfig config, const FaultFlags& flags);

struct FaultCounts {
  std::uint32_t delivered = 0;
  std::uint32_t dropouts = 0;
  std::uint32_t outliers = 0;
  std::uint32_t nans = 0;
  std::uint32_t stuck = 0;
  std::uint32_t delayed = 0;
};
nlohmann::json to_json(const FaultCounts& counts);

class FaultInjector {
 public:
  FaultInjector(const FaultConfig& config, std::uint64_t seed);

  // The clean reading of cycle `step` in; what the sensor delivers out
  // (nothing when dropped).
  std::optional<SensorReading> inject(std::uint32_t step, const SensorReading& clean);

  [[nodiscard]] const FaultCounts& counts() const { return counts_; }

 private:
  static constexpr int kHistory = 16;

  FaultConfig config_;
  std::uint64_t seed_;
  SensorReading history_[kHistory]{};       // clean readings by step, for delays
  std::uint32_t history_step_[kHistory]{};  // which step each slot holds
  bool history_valid_[kHistory]{};
  std::optional<SensorReading> last_delivered_;
  FaultCounts counts_{};
};

}  // namespace sextant::beacon::host
