#pragma once
// hal/: interfaces only (ArduPilot's AP_HAL), at the level of the hardware: a
// clock, a byte stream, an actuator taking an action index, a sensor
// delivering readings of the application's type, telemetry and the panic
// hook. Each board implements them: the host simulator (sim_host, and the
// applications' simulated worlds), the emulated targets (firmware/boards/) and
// the empty implementation for tests (empty_hal.hpp). Depends on core's
// value types (Status, Deadline), nothing else.
#include "sextant/hal/actuator.hpp"
#include "sextant/hal/byte_stream.hpp"
#include "sextant/hal/clock.hpp"
#include "sextant/hal/panic_hook.hpp"
#include "sextant/hal/sensor.hpp"
#include "sextant/hal/telemetry.hpp"

namespace sextant::hal {

// What a control loop is given: one board's drivers, for readings of type `Value`.
template <typename Value>
struct Hal {
  Sensor<Value>& sensor;
  Actuator& actuator;
  Clock& clock;
  Telemetry& telemetry;
};

}  // namespace sextant::hal
