// The mission application under every kind of board clock: the first cycle,
// a clock that starts at an arbitrary value, a 32-bit hardware counter that
// wraps, a clock that stalls, a clock that steps back (a broken board), and
// readings stamped in the future. Only a real sensor loss may hold the robot.
// And a planning clock apart from the board's (an image behind the link):
// the deadline runs on it, the mission's times stay on the board's clock.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>

#include "sextant/beacon/scenario.hpp"
#include "sextant/firmware/mission_loop.hpp"
#include "sextant/hal/counter_clock.hpp"
#include "sextant/hal/empty_hal.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_mcu.hpp"
#include "small_mission.hpp"

using namespace sextant;
using namespace sextant::firmware;
using namespace sextant::mission_test;

namespace {

// A reading at the belief's estimate (so the innovation gate passes it).
Reading reading_at_estimate(const beacon::Scenario& m, const App& app, std::uint64_t t) {
  const std::array<double, 2> est = app.estimate();
  Reading r;
  r.value.beacon = 0;
  r.value.measurement = {est[0] - m.model.beacons[0].x + 1e-3 * static_cast<double>(t % 997),
                         est[1] - m.model.beacons[0].y};
  r.timestamp_us = t;
  r.valid = true;
  return r;
}

// A clock the test sets to any value, including backwards (what a broken board would do).
class SettableClock final : public hal::Clock {
 public:
  [[nodiscard]] std::uint64_t now_us() const override { return now_; }
  std::uint64_t now_ = 0;
};

class FakeCounter final : public hal::Counter32 {
 public:
  explicit FakeCounter(std::uint32_t start) : value_(start) {}
  [[nodiscard]] std::uint32_t read() const override { return value_; }
  void advance(std::uint64_t ticks) { value_ += static_cast<std::uint32_t>(ticks); }

 private:
  std::uint32_t value_;
};

bool said(const hal::RecordingTelemetry& t, const char* what) { return std::strstr(t.last_line(), what) != nullptr; }

}  // namespace

TEST_CASE("the first cycle plans and acts, whatever the clock read at start") {
  const beacon::Scenario mission = beacon::default_scenario();
  Board board;
  SettableClock clock;
  const hal::Hal hal{board.sensor, board.actuator, clock, board.telemetry};
  App app(mission, small_config(), planner(), hal);
  // The board read "time since boot" at start, then the mission's own time
  // base (about 0) from its first cycle on. Such a step back is no sensor loss.
  clock.now_ = 3'600 * kSecond;
  REQUIRE(app.start(5) == Status::ok);
  clock.now_ = 0;
  const CycleReport r = app.cycle();
  CHECK(r.mode == hal::LoopMode::acting);
  CHECK(r.acted);
  CHECK(board.telemetry.lines() == 0);
}

TEST_CASE("a clock that starts at an arbitrary value") {
  const beacon::Scenario mission = beacon::default_scenario();
  for (const std::uint64_t start : {0x0ull, 123'456'789ull, 0xFFFFFF0000000000ull}) {
    CAPTURE(start);
    Board board;
    board.clock.set(start);
    App app(mission, small_config(), planner(), board.hal());
    REQUIRE(app.start(9) == Status::ok);
    for (int k = 0; k < 4; ++k) {
      const std::uint64_t t = start + static_cast<std::uint64_t>(k) * kSecond;
      board.clock.set(t);
      if (k > 0) REQUIRE(board.sensor.push(reading_at_estimate(mission, app, t)));
      const CycleReport r = app.cycle();
      CHECK(r.mode == hal::LoopMode::acting);
      CHECK(r.acted);
      CHECK(board.telemetry.last_record().time_us == t);
    }
    // And a real loss is still seen: no reading for longer than the timeout.
    board.clock.set(start + 7 * kSecond);
    CHECK(app.cycle().mode == hal::LoopMode::holding);
    CHECK(said(board.telemetry, "sensor lost"));
  }
}

TEST_CASE("a 32-bit hardware counter that wraps during the mission") {
  const beacon::Scenario mission = beacon::default_scenario();
  constexpr std::uint64_t kTicksPerUs = 25;
  // 1.5 s before the counter wraps (it wraps every 171.8 s at 25 MHz).
  FakeCounter counter(static_cast<std::uint32_t>(0x100000000ull - 1'500'000 * kTicksPerUs));
  hal::CounterClock clock(counter, kTicksPerUs);
  Board board;
  const hal::Hal hal{board.sensor, board.actuator, clock, board.telemetry};
  App app(mission, small_config(), planner(), hal);
  REQUIRE(app.start(13) == Status::ok);
  std::uint64_t previous = 0;
  for (int k = 0; k < 4; ++k) {
    if (k > 0) {
      counter.advance(kSecond * kTicksPerUs);
      REQUIRE(board.sensor.push(reading_at_estimate(mission, app, clock.now_us())));
    }
    const CycleReport r = app.cycle();
    CHECK(r.mode == hal::LoopMode::acting);
    CHECK(r.acted);
    if (k > 0) CHECK(board.telemetry.last_record().time_us > previous);
    previous = board.telemetry.last_record().time_us;
  }
  // The sensor goes quiet across no further wrap: the timeout still counts 4 s as 4 s.
  counter.advance(4 * kSecond * kTicksPerUs);
  CHECK(app.cycle().mode == hal::LoopMode::holding);
}

TEST_CASE("a clock that stalls holds no one back") {
  // A stalled timer: no time passes between cycles, so the sensor timeout
  // cannot run out and the planner's deadline never expires (planning ends by
  // its own budget).
  const beacon::Scenario mission = beacon::default_scenario();
  Board board;
  board.clock.set(42 * kSecond);
  App app(mission, small_config(), planner(), board.hal());
  REQUIRE(app.start(17) == Status::ok);
  for (int k = 0; k < 5; ++k) {
    const CycleReport r = app.cycle();
    CHECK(r.mode == hal::LoopMode::acting);
    CHECK(r.acted);
    CHECK(r.plan_status == Status::ok);
  }
}

TEST_CASE("readings stamped in the future are rejected and do not count as the sensor working") {
  const beacon::Scenario mission = beacon::default_scenario();
  Board board;
  App app(mission, small_config(), planner(), board.hal());
  REQUIRE(app.start(19) == Status::ok);
  for (int k = 1; k <= 4; ++k) {
    const std::uint64_t t = static_cast<std::uint64_t>(k) * kSecond;
    board.clock.set(t);
    REQUIRE(board.sensor.push(reading_at_estimate(mission, app, t + kSecond)));  // one second ahead of the clock
    const CycleReport r = app.cycle();
    CHECK_FALSE(r.reading_used);
    CHECK(r.mode == (k <= 3 ? hal::LoopMode::acting : hal::LoopMode::holding));
  }
  CHECK(app.gate_counts().by_verdict[static_cast<int>(beacon::GateVerdict::stale)] == 4);
  // A reading on the clock's time brings the robot back.
  board.clock.set(5 * kSecond);
  REQUIRE(board.sensor.push(reading_at_estimate(mission, app, 5 * kSecond)));
  const CycleReport r = app.cycle();
  CHECK(r.reading_used);
  CHECK(r.mode == hal::LoopMode::acting);
  CHECK(said(board.telemetry, "resuming"));
}

TEST_CASE("the planner's deadline runs on the planning clock, the mission's times on the board's clock") {
  // The board's clock is the host's tick time: it stands still during the
  // cycle. The planning clock is a timer that runs while the planner does.
  const beacon::Scenario mission = beacon::default_scenario();
  beacon::MissionAdapter adapter(mission);
  MissionConfig config = small_config();
  config.plan_budget_us = 10'000;
  using Loop = firmware::MissionLoop<beacon::MissionAdapter, Planner, 32>;

  Board board;
  board.clock.set(5 * kSecond);
  hal::ManualClock plan_clock(0, 1'000);  // 1 ms per reading: expires after a few checks
  Loop timed(adapter, config, planner(), board.hal(), plan_clock);
  REQUIRE(timed.start(21) == Status::ok);
  const CycleReport r = timed.cycle();
  CHECK(r.acted);
  CHECK(r.plan_status == Status::deadline_reached);
  CHECK(r.plan_time_us >= config.plan_budget_us);
  CHECK(board.telemetry.last_record().plan_time_us == r.plan_time_us);
  CHECK(board.telemetry.last_record().time_us == 5 * kSecond);  // the board's time, not the planning clock's

  // The same loop on the board's clock alone: the deadline cannot expire, the
  // session runs to its end and took no time on that clock.
  Board still;
  still.clock.set(5 * kSecond);
  Loop untimed(adapter, config, planner(), still.hal());
  REQUIRE(untimed.start(21) == Status::ok);
  const CycleReport u = untimed.cycle();
  CHECK(u.acted);
  CHECK(u.plan_status == Status::ok);
  CHECK(u.plan_time_us == 0);
  CHECK(still.telemetry.last_record().time_us == 5 * kSecond);
}

TEST_CASE("the planning deadline can be set between missions, never to zero") {
  const beacon::Scenario mission = beacon::default_scenario();
  beacon::MissionAdapter adapter(mission);
  Board board;
  hal::ManualClock plan_clock(0, 1'000);
  firmware::MissionLoop<beacon::MissionAdapter, Planner, 32> loop(adapter, small_config(), planner(), board.hal(),
                                                                  plan_clock);
  CHECK(loop.set_plan_budget_us(0) == Status::invalid_argument);
  REQUIRE(loop.set_plan_budget_us(3'000) == Status::ok);
  REQUIRE(loop.start(23) == Status::ok);
  const CycleReport r = loop.cycle();
  CHECK(r.plan_status == Status::deadline_reached);
  CHECK(r.plan_time_us >= 3'000);
  CHECK(r.plan_time_us < small_config().plan_budget_us);  // the new budget, not the config's 500 ms
}
