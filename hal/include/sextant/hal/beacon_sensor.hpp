#pragma once
// The beacon sensor (the paper's Experiment 3): the robot's position relative
// to one beacon, z = x - x_b, plus noise. A board delivers readings as they
// arrive; what it reports is all the firmware knows (ground truth stays in the
// simulator, ArduPilot SITL style).
#include <array>
#include <cstdint>

namespace sextant::hal {

struct BeaconReading {
  std::uint32_t beacon = 0;              // which beacon (index into the mission's beacon table)
  std::array<double, 2> measurement{};   // position relative to the beacon, metres
  std::uint64_t timestamp_us = 0;        // when it was taken, on the board's monotonic clock
  bool valid = false;                    // the sensor's own flag (false: it knows the value is bad)
};

class BeaconSensor {
 public:
  virtual ~BeaconSensor() = default;
  // The next reading, if one has arrived since the last call: true and `out`
  // filled; false and `out` untouched when there is none. Never blocks.
  [[nodiscard]] virtual bool poll(BeaconReading& out) = 0;
};

}  // namespace sextant::hal
