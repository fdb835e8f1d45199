#pragma once
// A sensor: delivers what the application's sensor measures (a reading of any
// plain value type: a range, a relative position, a bearing and an id...) with
// the time it was taken and the sensor's own validity flag. A board delivers
// readings as they arrive; what it reports is all the firmware knows (ground
// truth stays in the simulator, ArduPilot SITL style).
#include <cstdint>
#include <type_traits>

namespace sextant::hal {

template <typename Value>
struct Reading {
  static_assert(std::is_trivially_copyable_v<Value>, "a reading travels by copy: trivially copyable values only");
  Value value{};                   // what was measured
  std::uint64_t timestamp_us = 0;  // when, on the board's monotonic clock
  bool valid = false;              // the sensor's own flag (false: it knows the value is bad)
};

template <typename Value>
class Sensor {
 public:
  virtual ~Sensor() = default;
  // The next reading, if one has arrived since the last call: true and `out`
  // filled; false and `out` untouched when there is none. Never blocks.
  [[nodiscard]] virtual bool poll(Reading<Value>& out) = 0;
};

}  // namespace sextant::hal
