#pragma once
// Beacon navigation scenario files (docs/beacon-mission.md): JSON whose keys
// all are optional and overlay the built-in default scenario
// (sextant::beacon::default_scenario(), also examples/beacon-default.json).
// Every field is validated; a problem throws cli::InputError
// "FILE: JSON.PATH: expected ..., got ..." (exit code 3). Unknown keys are
// rejected by name; "faults" is reserved for the fault-injection issue.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "sextant/beacon/mission_limits.hpp"
#include "sextant/beacon/scenario.hpp"

namespace sextant::beacon::host {

// Limits of a scenario file (docs/beacon-mission.md, "Scenario files"), so
// that a hostile or mistyped file fails with a message instead of exhausting
// memory, time or the stack.
// The file itself: 2^20 bytes = 1 MiB (the default scenario is 634 bytes).
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{1} << 20;
// Arrays and objects nested in one another (a scenario needs 3; "faults" may
// hold more).
inline constexpr int kMaxScenarioNesting = 64;
// The ranges of the fields themselves are the mission's limits table,
// shared with the firmware's check of an uploaded mission
// (sextant/beacon/mission_limits.hpp).
using beacon::kMaxCoordinate;
using beacon::kMaxSteps;

struct ScenarioFile {
  beacon::Scenario scenario = beacon::default_scenario();
  nlohmann::json faults = nlohmann::json::object();  // reserved, passed through unread
  std::string source = "built-in default";
};

// Reads and validates a scenario file.
ScenarioFile read_scenario(const std::string& path);
// The same on text in memory; `name` stands for the file in messages.
ScenarioFile parse_scenario(const std::string& text, const std::string& name);
// The scenario as JSON (every key; reading it back gives the same scenario).
nlohmann::json scenario_to_json(const beacon::Scenario& scenario);

// A mission field as scenario files spell it, the element's index in place
// of "[]" (e.g. "obstacles[2].radius"), and its range as the reader's
// messages say it (e.g. "a number in (0, 1e+06]"): how the host names a field
// the firmware refused (the id of a mission_ack).
std::string mission_field_path(beacon::MissionField field, std::uint16_t index);
std::string mission_field_range(beacon::MissionField field);

}  // namespace sextant::beacon::host
