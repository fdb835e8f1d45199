// The mission application on the empty board: reading gate, sensor loss and
// recovery, no heap, and a short closed loop against a truth simulated here
// from the same beacon model.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "alloc_guard.hpp"
#include "sextant/beacon/firmware_profiles.hpp"
#include "sextant/beacon/scenario.hpp"
#include "sextant/firmware/mission_loop.hpp"
#include "sextant/hal/empty_hal.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_mcu.hpp"
#include "small_mission.hpp"

using namespace sextant;
using namespace sextant::firmware;
using namespace sextant::mission_test;

namespace {

// What the sensor would report for the true position `x` (beacon 0, no noise).
Reading reading_at(const beacon::Scenario& m, beacon::Point2 x, std::uint64_t t) {
  Reading r;
  r.value.beacon = 0;
  r.value.measurement = {x.x - m.model.beacons[0].x, x.y - m.model.beacons[0].y};
  r.timestamp_us = t;
  r.valid = true;
  return r;
}

}  // namespace

TEST_CASE("start refuses settings out of range") {
  const beacon::Scenario mission = beacon::default_scenario();
  Board board;
  MissionConfig bad = small_config();
  bad.sensor_timeout_us = 0;
  App app(mission, bad, planner(), board.hal());
  CHECK(app.start(1) == Status::invalid_argument);
  MissionConfig too_many = small_config();
  too_many.filter_particles = 33;
  App app2(mission, too_many, planner(), board.hal());
  CHECK(app2.start(1) == Status::invalid_argument);
  beacon::GateConfig nan_gate;
  nan_gate.innovation_chi2 = std::numeric_limits<double>::quiet_NaN();
  App app3(mission, small_config(), planner(), board.hal(), nan_gate);
  CHECK(app3.start(1) == Status::invalid_argument);
}

TEST_CASE("the gate rejects each kind of bad reading for its own reason") {
  const beacon::Scenario mission = beacon::default_scenario();
  Board board;
  App app(mission, small_config(), planner(), board.hal());
  REQUIRE(app.start(7) == Status::ok);
  board.clock.set(kSecond);
  const beacon::Point2 truth = mission.true_start;

  Reading good = reading_at(mission, truth, kSecond);
  Reading flagged = good;
  flagged.valid = false;
  flagged.value.measurement[0] += 0.01;
  Reading nan = good;
  nan.value.measurement[1] = std::numeric_limits<double>::quiet_NaN();
  Reading inf = good;
  inf.value.measurement[0] = std::numeric_limits<double>::infinity();
  Reading far = good;
  far.value.measurement[0] = 1.0e6;
  Reading unknown = good;
  unknown.value.beacon = 5;
  unknown.value.measurement[0] += 0.02;
  Reading old = good;
  old.timestamp_us = 0;  // 1 s old: beyond max_age
  old.value.measurement[0] += 0.03;
  Reading outlier = good;
  outlier.value.measurement[0] += 4.0;  // 4 m off: far outside the belief's spread
  for (const Reading& r : {flagged, nan, inf, far, unknown, old, outlier, good}) REQUIRE(board.sensor.push(r));

  test::AllocationGuard guard;
  const CycleReport report = app.cycle();
  CHECK(guard.allocations() == 0);
  CHECK(report.readings_seen == 8);
  CHECK(report.reading_used);
  const auto& c = app.gate_counts();
  CHECK(c.by_verdict[static_cast<int>(beacon::GateVerdict::flagged_invalid)] == 1);
  CHECK(c.by_verdict[static_cast<int>(beacon::GateVerdict::not_finite)] == 2);
  CHECK(c.by_verdict[static_cast<int>(beacon::GateVerdict::out_of_range)] == 1);
  CHECK(c.by_verdict[static_cast<int>(beacon::GateVerdict::unknown_beacon)] == 1);
  CHECK(c.by_verdict[static_cast<int>(beacon::GateVerdict::stale)] == 1);
  CHECK(c.by_verdict[static_cast<int>(beacon::GateVerdict::outlier)] == 1);
  CHECK(c.accepted() == 1);

  // The same bits again next cycle: a stuck sensor.
  board.clock.set(2 * kSecond);
  Reading stuck = good;
  stuck.timestamp_us = 2 * kSecond;
  REQUIRE(board.sensor.push(stuck));
  app.cycle();
  CHECK(app.gate_counts().by_verdict[static_cast<int>(beacon::GateVerdict::stuck)] == 1);
}

TEST_CASE("without valid readings the robot holds still, says so, and resumes when they return") {
  const beacon::Scenario mission = beacon::default_scenario();
  Board board;
  App app(mission, small_config(), planner(), board.hal());
  REQUIRE(app.start(3) == Status::ok);
  // Cycles at 1 s intervals with no readings at all.
  for (int k = 1; k <= 3; ++k) {
    board.clock.set(static_cast<std::uint64_t>(k) * kSecond);
    const CycleReport r = app.cycle();
    CHECK(r.mode == hal::LoopMode::acting);
    CHECK(r.acted);
  }
  board.clock.set(4 * kSecond);
  CycleReport r = app.cycle();
  CHECK(r.mode == hal::LoopMode::holding);
  CHECK_FALSE(r.acted);
  CHECK(board.actuator.holding());
  CHECK(std::strstr(board.telemetry.last_line(), "sensor lost") != nullptr);
  CHECK(board.telemetry.last_record().mode == hal::LoopMode::holding);
  const std::uint32_t lines = board.telemetry.lines();
  board.clock.set(5 * kSecond);
  r = app.cycle();
  CHECK(r.mode == hal::LoopMode::holding);
  CHECK(board.telemetry.lines() == lines);  // said once, not every cycle
  // A reading consistent with the belief brings the robot back. (The robot
  // moved three times before holding, so the reading is at the estimate.)
  board.clock.set(6 * kSecond);
  const std::array<double, 2> est = app.estimate();
  REQUIRE(board.sensor.push(reading_at(mission, {est[0], est[1]}, 6 * kSecond)));
  r = app.cycle();
  CHECK(r.reading_used);
  CHECK(r.mode == hal::LoopMode::acting);
  CHECK(r.acted);
  CHECK_FALSE(board.actuator.holding());
  CHECK(std::strstr(board.telemetry.last_line(), "resuming") != nullptr);
}

TEST_CASE("closed loop on the empty board reaches the default mission's goal") {
  // The truth moves by the same model (its own random stream); readings are
  // the model's noisy observations of it.
  const beacon::Scenario mission = beacon::default_scenario();
  const beacon::BeaconModel model(mission.model);
  Board board;
  MissionConfig config = small_config();
  App app(mission, config, planner(), board.hal());
  REQUIRE(app.start(11) == Status::ok);
  const RandomStream world(11, 0x3011Dull, Purpose::world);
  beacon::Point2 truth = mission.true_start;
  bool reached = false;
  int collisions = 0;
  test::AllocationGuard guard;
  for (int k = 0; k < 20 && !reached; ++k) {
    const std::uint64_t t = static_cast<std::uint64_t>(k) * kSecond;
    board.clock.set(t);
    if (k > 0) {
      const beacon::Point2 z = model.sample_observation(truth, 0, world, static_cast<std::uint32_t>(2 * k + 1));
      Reading r;
      r.value.measurement = {z.x, z.y};
      r.timestamp_us = t;
      r.valid = true;
      REQUIRE(board.sensor.push(r));
    }
    const CycleReport report = app.cycle();
    if (report.acted)
      truth = model.step(truth, static_cast<int>(report.action), world, static_cast<std::uint32_t>(2 * k));
    if (model.in_obstacle(truth)) ++collisions;
    const double dx = truth.x - mission.model.goal.x, dy = truth.y - mission.model.goal.y;
    reached = std::sqrt(dx * dx + dy * dy) <= mission.goal_radius;
  }
  CHECK(guard.allocations() == 0);
  CHECK(reached);
  CHECK(collisions == 0);
  CHECK(app.gate_counts().rejected() == 0);
}

TEST_CASE("the footprint of each firmware profile (the table of docs/targets.md)") {
  using McuApp = AppOf<beacon::McuFirmware::Planner, beacon::McuFirmware::kMaxFilterParticles>;
  using DefaultApp = AppOf<beacon::DefaultFirmware::Planner, beacon::DefaultFirmware::kMaxFilterParticles>;
  MESSAGE("mcu: planner " << sizeof(beacon::McuFirmware::Planner) << " bytes, app " << sizeof(McuApp)
                          << " bytes; default: planner " << sizeof(beacon::DefaultFirmware::Planner) << " bytes, app "
                          << sizeof(DefaultApp) << " bytes");
  // The MCU image holds the planner and the app in 512 KiB with room for the stack and the rest.
  CHECK(sizeof(beacon::McuFirmware::Planner) + sizeof(McuApp) < 384u * 1024);
}
