#pragma once
// Beacon navigation scenario files (docs/beacon-mission.md): JSON whose keys
// all are optional and overlay the built-in default scenario
// (sextant::beacon::default_scenario(), also examples/beacon-default.json).
// Every field is validated; a problem throws cli::InputError
// "FILE: JSON.PATH: expected ..., got ..." (exit code 3). Unknown keys are
// rejected by name; "faults" is reserved for the fault-injection issue.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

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
// Coordinates beyond this are surely a mistake (and would lose precision).
inline constexpr double kMaxCoordinate = 1e6;
inline constexpr int kMaxSteps = 1000;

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

}  // namespace sextant::beacon::host
