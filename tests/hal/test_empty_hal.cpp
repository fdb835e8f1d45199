// The HAL's own logic: the clock deadline, the panic scope, and the empty
// board that the firmware's tests run on.
#include <doctest/doctest.h>

#include <cstring>

#include "alloc_guard.hpp"
#include "sextant/hal/empty_hal.hpp"

using namespace sextant;
using namespace sextant::hal;

namespace {
// A reading type of the test's own: the HAL holds any plain value.
struct RangeReading {
  std::uint32_t id = 0;
  double range = 0.0;
};
using TestSensor = QueuedSensor<RangeReading>;
}  // namespace

TEST_CASE("clock deadline expires exactly when the clock reaches start + budget") {
  ManualClock clock(1000);
  test::AllocationGuard guard;
  const ClockDeadline deadline(clock, 250);
  CHECK(deadline.end_us() == 1250);
  CHECK_FALSE(deadline.expired());
  clock.advance(249);
  CHECK_FALSE(deadline.expired());
  clock.advance(1);
  CHECK(deadline.expired());
  CHECK(guard.allocations() == 0);
}

TEST_CASE("clock deadline saturates instead of wrapping around") {
  ManualClock clock(UINT64_MAX - 5);
  const ClockDeadline deadline(clock, 100);
  CHECK(deadline.end_us() == UINT64_MAX);
  CHECK_FALSE(deadline.expired());
}

TEST_CASE("a clock that steps on every reading bounds a deadline loop") {
  ManualClock clock(0, 10);
  const ClockDeadline deadline(clock, 100);  // reads the clock once (t=0)
  int checks = 0;
  while (!deadline.expired()) ++checks;
  CHECK(checks == 9);  // readings at 10..90 are before the end, 100 is not
}

TEST_CASE("manual clock never goes back") {
  ManualClock clock(500);
  clock.set(400);
  CHECK(clock.now_us() == 500);
  clock.set(600);
  CHECK(clock.now_us() == 600);
}

TEST_CASE("queued sensor yields readings in order and refuses beyond its capacity") {
  TestSensor sensor;
  test::AllocationGuard guard;
  Reading<RangeReading> r;
  CHECK_FALSE(sensor.poll(r));
  for (std::uint32_t i = 0; i < TestSensor::kCapacity; ++i) {
    Reading<RangeReading> in;
    in.value.id = i;
    in.timestamp_us = 100 * i;
    in.valid = true;
    REQUIRE(sensor.push(in));
  }
  Reading<RangeReading> extra;
  CHECK_FALSE(sensor.push(extra));
  for (std::uint32_t i = 0; i < TestSensor::kCapacity; ++i) {
    REQUIRE(sensor.poll(r));
    CHECK(r.value.id == i);
    CHECK(r.timestamp_us == 100 * i);
  }
  CHECK_FALSE(sensor.poll(r));
  CHECK(guard.allocations() == 0);
}

TEST_CASE("recording actuator rejects actions the board does not have") {
  RecordingActuator drive(4);
  CHECK(drive.apply(3) == Status::ok);
  CHECK(drive.last_action() == 3);
  CHECK(drive.apply(4) == Status::invalid_argument);
  CHECK(drive.last_action() == 3);
  CHECK(drive.applied() == 1);
  drive.hold();
  CHECK(drive.holding());
  CHECK(drive.apply(0) == Status::ok);
  CHECK_FALSE(drive.holding());
}

TEST_CASE("recording telemetry keeps the last record and truncates long lines") {
  RecordingTelemetry telemetry;
  StepRecord record;
  record.step = 7;
  record.mode = LoopMode::holding;
  telemetry.record(record);
  CHECK(telemetry.records() == 1);
  CHECK(telemetry.last_record().step == 7);
  CHECK(std::strcmp(to_string(telemetry.last_record().mode), "holding") == 0);
  char long_line[200];
  std::memset(long_line, 'x', sizeof(long_line) - 1);
  long_line[sizeof(long_line) - 1] = '\0';
  telemetry.log(LogLevel::warning, long_line);
  CHECK(std::strlen(telemetry.last_line()) == RecordingTelemetry::kLineCapacity - 1);
  CHECK(telemetry.last_level() == LogLevel::warning);
}

namespace {
int g_first_calls = 0;
void first_handler(const char*, const char*, int) { ++g_first_calls; }
void second_handler(const char*, const char*, int) {}
}  // namespace

TEST_CASE("panic handler scope installs a handler and restores the previous one") {
  const PanicHandler outer = set_panic_handler(first_handler);
  {
    const PanicHandlerScope scope(second_handler);
    const bool scoped_is_installed = set_panic_handler(second_handler) == second_handler;
    CHECK(scoped_is_installed);
  }
  const bool outer_restored = set_panic_handler(outer) == first_handler;
  CHECK(outer_restored);
  CHECK(g_first_calls == 0);
}

TEST_CASE("the empty board wires its drivers into a Hal") {
  EmptyHal<RangeReading> board;
  Hal<RangeReading> hal = board.hal();
  Reading<RangeReading> r;
  r.valid = true;
  r.value.range = 2.5;
  REQUIRE(board.sensor.push(r));
  Reading<RangeReading> out;
  CHECK(hal.sensor.poll(out));
  CHECK(out.valid);
  CHECK(out.value.range == doctest::Approx(2.5));
  CHECK(hal.actuator.apply(2) == Status::ok);
  CHECK(board.actuator.last_action() == 2);
  board.clock.advance(42);
  CHECK(hal.clock.now_us() == 42);
}
