#pragma once
// hal/: interfaces only (ArduPilot's AP_HAL). Each board implements them: the
// host simulator (sim_host/world/sim_board), the emulated targets
// (firmware/boards/), and the empty implementation for tests (empty_hal.hpp).
// Depends on core's value types, nothing else.
#include "sextant/hal/beacon_sensor.hpp"
#include "sextant/hal/clock.hpp"
#include "sextant/hal/drive.hpp"
#include "sextant/hal/panic_hook.hpp"
#include "sextant/hal/telemetry.hpp"

namespace sextant::hal {

// What the mission application is given: one board's drivers.
struct Hal {
  BeaconSensor& sensor;
  Drive& drive;
  Clock& clock;
  Telemetry& telemetry;
};

}  // namespace sextant::hal
