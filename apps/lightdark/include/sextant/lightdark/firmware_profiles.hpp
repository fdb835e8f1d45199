#pragma once
// LightDark1D's firmware profile: the model on the generic model adapter
// (firmware/model_adapter.hpp; the reading is the observation, a double),
// with the MCU's capacities, so that the images fly it (`sextant pil
// --problem lightdark`) and `sextant run --problem lightdark --profile mcu`
// flies the same settings in process.
#include <cstddef>
#include <cstdint>

#include "sextant/base/random.hpp"
#include "sextant/firmware/mission_config.hpp"
#include "sextant/firmware/model_firmware.hpp"
#include "sextant/firmware/profile.hpp"
#include "sextant/lightdark/lightdark1d.hpp"
#include "sextant/sparse/profile_mcu.hpp"

namespace sextant::lightdark {

// Draw i of b0 = N(2, 3^2): the filter's particle i, and with the world's
// stream the true start.
struct StartDraw {
  LightDarkState operator()(const RandomStream& stream, std::uint32_t i) const {
    return LightDarkState{kStartMean + kStartStd * stream.normal(i), 0, 0};
  }
};

// MCU: 32 filter particles, the adaptive planner with depth 3 (McuProfile's
// deepest: walking home takes steps), C = 8, N = 16, 50 iterations.
struct McuFirmware : firmware::AdaptiveModelFirmware<LightDark1D, StartDraw, sparse::McuProfile> {
  static constexpr firmware::MissionConfig config() {
    firmware::MissionConfig c;
    c.filter_particles = 32;
    c.planner.depth = 3;
    c.planner.obs_samples = 8;
    c.planner.particles = 16;
    c.planner.max_iterations = 50;
    return c;
  }
};
static_assert(firmware::settings_fit<McuFirmware>());

}  // namespace sextant::lightdark
