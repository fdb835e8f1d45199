// The host board: fault injection (rates, kinds, scenario validation) and
// the firmware application's closed loop on the simulated world, in process.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <string>

#include "cli_common.hpp"
#include "sextant/beacon/host/faults.hpp"
#include "sextant/beacon/host/sim_board.hpp"

using namespace sextant;
using namespace sextant::beacon::host;

namespace {

beacon::SensorReading clean(std::uint32_t step) {
  beacon::SensorReading r;
  r.value.measurement = {1.0 + 0.001 * step, -2.0};
  r.timestamp_us = 1'000'000ull * step;
  r.valid = true;
  return r;
}

}  // namespace

TEST_CASE("fault injection delivers each fault kind at its rate, reproducibly") {
  FaultConfig c;
  c.dropout = 0.2;
  c.outlier = 0.1;
  FaultInjector a(c, 42), b(c, 42);
  int dropped = 0, displaced = 0;
  constexpr int kSteps = 20000;
  for (std::uint32_t k = 0; k < kSteps; ++k) {
    const std::optional<beacon::SensorReading> ra = a.inject(k, clean(k));
    const std::optional<beacon::SensorReading> rb = b.inject(k, clean(k));
    REQUIRE(ra.has_value() == rb.has_value());
    if (!ra) {
      ++dropped;
      continue;
    }
    CHECK(std::bit_cast<std::uint64_t>(ra->value.measurement[0]) ==
          std::bit_cast<std::uint64_t>(rb->value.measurement[0]));
    const double dx = ra->value.measurement[0] - clean(k).value.measurement[0],
                 dy = ra->value.measurement[1] - clean(k).value.measurement[1];
    const double d = std::sqrt(dx * dx + dy * dy);
    if (d > 1e-9) {
      ++displaced;
      CHECK(d == doctest::Approx(c.outlier_distance));
    }
  }
  CHECK(dropped == a.counts().dropouts);
  CHECK(displaced == a.counts().outliers);
  CHECK(dropped / double(kSteps) == doctest::Approx(0.2).epsilon(0.05));
  // Outliers are drawn among the delivered readings.
  CHECK(displaced / double(kSteps - dropped) == doctest::Approx(0.1).epsilon(0.1));
}

TEST_CASE("NaN, stuck and delayed readings look as they should") {
  SUBCASE("nan") {
    FaultConfig c;
    c.nan = 1.0;
    FaultInjector f(c, 1);
    const auto r = f.inject(3, clean(3));
    REQUIRE(r);
    CHECK(std::isnan(r->value.measurement[0]));
    CHECK(std::isnan(r->value.measurement[1]));
  }
  SUBCASE("stuck repeats the previous report bit for bit, with a fresh timestamp") {
    FaultConfig c;
    c.stuck = 1.0;
    FaultInjector f(c, 1);
    const auto first = f.inject(0, clean(0));  // nothing to repeat yet
    const auto second = f.inject(1, clean(1));
    REQUIRE(first);
    REQUIRE(second);
    CHECK(std::bit_cast<std::uint64_t>(second->value.measurement[0]) ==
          std::bit_cast<std::uint64_t>(first->value.measurement[0]));
    CHECK(second->timestamp_us == clean(1).timestamp_us);
    CHECK(f.counts().stuck == 1);
  }
  SUBCASE("delayed delivers the reading of delay_steps ago, old timestamp and all") {
    FaultConfig c;
    c.delay = 1.0;
    c.delay_steps = 2;
    FaultInjector f(c, 1);
    (void)f.inject(0, clean(0));
    (void)f.inject(1, clean(1));
    const auto r = f.inject(2, clean(2));
    REQUIRE(r);
    CHECK(r->timestamp_us == clean(0).timestamp_us);
    CHECK(r->value.measurement[0] == doctest::Approx(clean(0).value.measurement[0]));
  }
}

TEST_CASE("the scenario's faults object is validated field by field") {
  CHECK(faults_from_json(nlohmann::json::parse(R"({"dropout": 0.2, "outlier": 0.05})"), "s.json").dropout ==
        doctest::Approx(0.2));
  try {
    (void)faults_from_json(nlohmann::json::parse(R"({"dropout": 1.5})"), "s.json");
    FAIL("accepted a probability of 1.5");
  } catch (const cli::InputError& e) {
    CHECK(std::string(e.what()).find("s.json: faults.dropout: expected a probability in [0, 1]") == 0);
  }
  try {
    (void)faults_from_json(nlohmann::json::parse(R"({"droput": 0.1})"), "s.json");
    FAIL("accepted an unknown key");
  } catch (const cli::InputError& e) {
    CHECK(std::string(e.what()).find("s.json: faults.droput: unknown key") == 0);
  }
  CHECK_THROWS_AS(faults_from_json(nlohmann::json::parse(R"({"delay_steps": 0})"), "s.json"), cli::InputError);
  CHECK_THROWS_AS(faults_from_json(nlohmann::json::parse(R"([1, 2])"), "s.json"), cli::InputError);
}

TEST_CASE("with 20% dropouts and 5% outliers the MCU profile still reaches the goal on most seeds") {
  const beacon::Scenario mission = beacon::default_scenario();
  int reached = 0;
  constexpr int kSeeds = 20;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    auto fw = make_in_process_firmware(mission, ProfileKind::mcu, sparse::PlannerKind::adaptive);
    LoopOptions o;
    o.seed = static_cast<std::uint64_t>(seed);
    o.steps = 20;
    o.faults.dropout = 0.2;
    o.faults.outlier = 0.05;
    const LoopResult r = run_closed_loop(mission, o, *fw);
    if (r.reached_goal) ++reached;
    // Only outliers can be rejected here (dropouts never arrive): the gate
    // rejected each 3 m outlier and no clean reading.
    REQUIRE_FALSE(r.telemetry.empty());
    CHECK(r.telemetry.back().readings_rejected == r.faults.outliers);
  }
  MESSAGE("reached the goal on " << reached << " of " << kSeeds << " seeds");
  CHECK(reached >= 16);  // measured 20/20 at the time of writing (docs/targets.md)
}

TEST_CASE("a sensor that goes silent makes the robot hold and say so, and it resumes") {
  // Dropout 1 from the start: no reading ever arrives, so after the timeout
  // (3 cycles of 1 s) the robot holds for the rest of the run.
  const beacon::Scenario mission = beacon::default_scenario();
  auto fw = make_in_process_firmware(mission, ProfileKind::mcu, sparse::PlannerKind::adaptive);
  LoopOptions o;
  o.seed = 9;
  o.steps = 8;
  o.faults.dropout = 1.0;
  const LoopResult r = run_closed_loop(mission, o, *fw);
  CHECK_FALSE(r.reached_goal);
  CHECK(r.holds == 4);  // cycles 4..7 (now - last valid > 3 s)
  for (int k = 0; k < 4; ++k) CHECK(r.actions[static_cast<std::size_t>(k)] >= 0);
  for (int k = 4; k < 8; ++k) CHECK(r.actions[static_cast<std::size_t>(k)] == -1);
  bool said_so = false;
  for (const std::string& line : r.logs) said_so = said_so || line.find("sensor lost") != std::string::npos;
  CHECK(said_so);
}

TEST_CASE("the in-process firmware is deterministic for a seed") {
  const beacon::Scenario mission = beacon::default_scenario();
  LoopOptions o;
  o.seed = 5;
  o.steps = 14;
  o.faults.dropout = 0.2;
  o.faults.outlier = 0.05;
  auto a = make_in_process_firmware(mission, ProfileKind::mcu, sparse::PlannerKind::adaptive);
  auto b = make_in_process_firmware(mission, ProfileKind::mcu, sparse::PlannerKind::adaptive);
  const LoopResult ra = run_closed_loop(mission, o, *a);
  const LoopResult rb = run_closed_loop(mission, o, *b);
  CHECK(ra.actions == rb.actions);
  CHECK(std::bit_cast<std::uint64_t>(ra.total_reward) == std::bit_cast<std::uint64_t>(rb.total_reward));
}

TEST_CASE("the in-process firmware reports the planner it runs") {
  // describe()'s "planner" comes from the planner type the endpoint was built with.
  const beacon::Scenario mission = beacon::default_scenario();
  for (const ProfileKind profile : {ProfileKind::mcu, ProfileKind::default_profile}) {
    CAPTURE(static_cast<int>(profile));
    CHECK(make_in_process_firmware(mission, profile, sparse::PlannerKind::full)->describe()["planner"] == "full");
    CHECK(make_in_process_firmware(mission, profile, sparse::PlannerKind::adaptive)->describe()["planner"] ==
          "adaptive");
  }
}
