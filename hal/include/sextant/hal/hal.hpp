#pragma once
// hal/: interfaces only (ArduPilot's AP_HAL). Each board implements them: the
// host simulator (sim_host/), the emulated targets (firmware/boards/), and the
// empty implementation for tests (empty_hal.hpp). Depends on core's value
// types, nothing else. Filled in by the HAL/firmware work.
