#pragma once
// Beacon navigation scenario files (docs/beacon-mission.md): JSON whose keys
// all are optional and overlay the built-in default scenario
// (sextant::beacon::default_mission(), also examples/beacon-default.json).
// Every field is validated; a problem throws cli::InputError
// "FILE: JSON.PATH: expected ..., got ..." (exit code 3). Unknown keys are
// rejected by name; "faults" is reserved for the fault-injection issue.
#include <nlohmann/json.hpp>
#include <string>

#include "sextant/beacon/beacon_mission.hpp"

namespace sextant::io {

struct Scenario {
  beacon::BeaconMission mission = beacon::default_mission();
  nlohmann::json faults = nlohmann::json::object();  // reserved, passed through unread
  std::string source = "built-in default";
};

// Reads and validates a scenario file.
Scenario read_scenario(const std::string& path);
// The same on text in memory; `name` stands for the file in messages.
Scenario parse_scenario(const std::string& text, const std::string& name);
// The scenario as JSON (every key; reading it back gives the same scenario).
nlohmann::json scenario_to_json(const beacon::BeaconMission& mission);

}  // namespace sextant::io
