// Scenario files: the built-in default equals examples/beacon-default.json,
// overlays keep the defaults they do not mention, and every bad file in
// tests/data/scenarios/bad is rejected with a message naming the file and
// the JSON path of the offending field.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_common.hpp"
#include "sextant/beacon/host/scenario_file.hpp"

using sextant::beacon::host::parse_scenario;
using sextant::beacon::host::read_scenario;
using sextant::beacon::host::scenario_to_json;

namespace {
const std::string kData = std::string(SEXTANT_SOURCE_DIR) + "/tests/data/scenarios/";

std::string error_of(const std::string& file) {
  try {
    (void)read_scenario(kData + "bad/" + file);
  } catch (const sextant::cli::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}
}  // namespace

TEST_CASE("examples/beacon-default.json is the built-in default scenario") {
  const auto from_file = read_scenario(std::string(SEXTANT_SOURCE_DIR) + "/examples/beacon-default.json");
  const sextant::beacon::host::ScenarioFile built_in;
  CHECK(scenario_to_json(from_file.scenario) == scenario_to_json(built_in.scenario));
}

TEST_CASE("the JSON form reads back to the same scenario") {
  const sextant::beacon::host::ScenarioFile built_in;
  const auto text = scenario_to_json(built_in.scenario).dump();
  CHECK(scenario_to_json(parse_scenario(text, "round-trip").scenario) == scenario_to_json(built_in.scenario));
}

TEST_CASE("given keys overlay the default; the rest stays") {
  const auto sc = read_scenario(kData + "good/beacons_only.json");
  const sextant::beacon::host::ScenarioFile d;
  REQUIRE(sc.scenario.model.beacons.size() == 2);
  CHECK(sc.scenario.model.beacons[1].x == doctest::Approx(8.0));
  CHECK(sc.scenario.model.obstacles.size() == d.scenario.model.obstacles.size());
  CHECK(sc.scenario.steps == d.scenario.steps);

  const auto o = read_scenario(kData + "good/overlay.json");
  REQUIRE(o.scenario.model.obstacles.size() == 3);
  CHECK(o.scenario.model.obstacles[0].penalty == doctest::Approx(20.0));
  CHECK(o.scenario.model.obstacles[1].radius == doctest::Approx(1.0));  // obstacle defaults
  CHECK(o.scenario.model.goal.x == doctest::Approx(6.0));
  CHECK(o.scenario.model.reward_scale == doctest::Approx(50.0));
  CHECK(o.scenario.model.noise_law == sextant::beacon::NoiseLaw::paper_literal);
  CHECK(o.scenario.steps == 12);
  CHECK(o.faults.contains("anything"));

  const auto all = read_scenario(kData + "good/all_fields.json");
  CHECK(all.scenario.model.actions.size() == 2);
  CHECK(all.scenario.initial_cov[0][1] == doctest::Approx(0.05));
  CHECK(all.scenario.model.discount == doctest::Approx(0.95));
  CHECK(all.scenario.model.noise_base_var == doctest::Approx(0.04));
}

TEST_CASE("bad scenario files are rejected with the file and the field") {
  struct Case {
    const char* file;
    const char* fragment;
  };
  const Case cases[] = {
      {"negative_radius.json", "obstacles[2].radius: expected a number in (0, 1e+06], got -1"},
      {"no_beacons.json", "beacons: expected an array of 1 to 8 entries"},
      {"too_many_beacons.json", "beacons: expected an array of 1 to 8 entries"},
      {"beacon_not_number.json", "beacons[0][1]: expected a number"},
      {"beacon_three_coords.json", "beacons[0]: expected a point [x, y]"},
      {"negative_reward_scale.json", "goal.reward_scale: expected a number in [0, 1e+09], got -5"},
      {"zero_epsilon.json", "goal.epsilon: expected a number"},
      {"unknown_law.json", "observation_noise.law: expected one of"},
      {"zero_base_var.json", "observation_noise.base_var: expected a number in (0, 100]"},
      {"cov_not_pd.json", "initial_belief.cov: expected a symmetric positive definite"},
      {"cov_not_symmetric.json", "initial_belief.cov: expected a symmetric positive definite"},
      {"negative_motion_var.json", "motion_noise_var: expected a number in (0, 100]"},
      {"too_many_actions.json", "actions: expected an array of 1 to 4 entries"},
      {"zero_steps.json", "steps: expected an integer in [1, 1000], got 0"},
      {"fractional_steps.json", "steps: expected an integer in [1, 1000], got 2.5"},
      {"negative_goal_radius.json", "goal_radius: expected a number"},
      {"unknown_key.json", "beacon: unknown key"},
      {"unknown_obstacle_key.json", "obstacles[0].size: unknown key"},
      {"obstacle_without_center.json", "obstacles[0].center: expected a point [x, y] (required)"},
      {"overflow_number.json", "expected valid JSON"},
      {"truncated.json", "expected valid JSON"},
      {"not_object.json", "(top level): expected an object"},
      {"discount_above_one.json", "discount: expected a number in (0, 1], got 1.5"},
      {"faults_not_object.json", "faults: expected an object, got 3"},
  };
  for (const Case& c : cases) {
    const std::string file = c.file;
    CAPTURE(file);
    const std::string message = error_of(c.file);
    CAPTURE(message);
    CHECK(message.find(std::string("bad/") + c.file + ": ") != std::string::npos);
    CHECK(message.find(c.fragment) != std::string::npos);
  }
}

TEST_CASE("a missing file or a directory is an input error that names the reason") {
  // error_of() reads from bad/: a file that is not there, and bad/ itself.
  CHECK(error_of("no-such-file.json") ==
        kData + "bad/no-such-file.json: file: expected a readable file, got 'No such file or directory'");
  CHECK(error_of("") == kData + "bad/: file: expected a readable file, got a directory");
}

TEST_CASE("scenario limits: nesting deeper than kMaxScenarioNesting is refused with its line") {
  CHECK(error_of("deep_nesting.json") ==
        kData + "bad/deep_nesting.json:2: (parse): expected arrays and objects nested at most 64 deep, got deeper");
  static_assert(sextant::beacon::host::kMaxScenarioNesting == 64);
  // Exactly the limit is fine ("faults" is passed through unread); brackets
  // inside strings do not count.
  const std::string inside = std::string(62, '[') + std::string(62, ']');
  CHECK_NOTHROW(parse_scenario("{\"faults\": {\"x\": " + inside + ", \"s\": \"[[[[\\\"{{{{\"}}", "limit.json"));
  CHECK_THROWS_WITH_AS(parse_scenario("{\"faults\": {\"x\": [" + inside + "]}}", "deeper.json"),
                       "deeper.json:1: (parse): expected arrays and objects nested at most 64 deep, got deeper",
                       sextant::cli::InputError);
}

TEST_CASE("scenario limits: a file larger than kMaxScenarioBytes is refused before it is read") {
  const std::string path = (std::filesystem::temp_directory_path() / "sextant_test_scenario_huge.json").string();
  { std::ofstream(path) << "{}"; }
  std::filesystem::resize_file(path, sextant::beacon::host::kMaxScenarioBytes + 1);  // sparse: no disk used
  try {
    (void)read_scenario(path);
    FAIL("accepted");
  } catch (const sextant::cli::InputError& e) {
    CHECK(std::string(e.what()) == path + ": file: expected at most 1048576 bytes, got 1048577");
  }
  std::filesystem::remove(path);
  // The same text in memory.
  std::string text = "{\"faults\": {\"x\": \"" + std::string(sextant::beacon::host::kMaxScenarioBytes, 'a') + "\"}}";
  CHECK_THROWS_WITH_AS(parse_scenario(text, "big.json"), "big.json: file: expected at most 1048576 bytes, got 1048597",
                       sextant::cli::InputError);
}

TEST_CASE("a field the firmware refuses is named and ranged as the reader names and ranges it") {
  using sextant::beacon::MissionField;
  using sextant::beacon::host::mission_field_path;
  using sextant::beacon::host::mission_field_range;
  CHECK(mission_field_path(MissionField::obstacle_radius, 2) == "obstacles[2].radius");
  CHECK(mission_field_path(MissionField::action, 0) == "actions[0]");
  CHECK(mission_field_path(MissionField::discount, 0xFFFF) == "discount");
  // The same words as the reader's message for the same field of a file.
  const std::string radius = error_of("negative_radius.json");
  CHECK(radius.find("obstacles[2].radius: expected " + mission_field_range(MissionField::obstacle_radius)) !=
        std::string::npos);
  const std::string discount = error_of("discount_above_one.json");
  CHECK(discount.find("discount: expected " + mission_field_range(MissionField::discount)) != std::string::npos);
  const std::string steps = error_of("zero_steps.json");
  CHECK(steps.find("steps: expected " + mission_field_range(MissionField::steps)) != std::string::npos);
  const std::string beacons = error_of("too_many_beacons.json");
  CHECK(beacons.find("beacons: expected " + mission_field_range(MissionField::beacons)) != std::string::npos);
}
