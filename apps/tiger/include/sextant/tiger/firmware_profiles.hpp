#pragma once
// Tiger's firmware profile: the model on the generic model adapter
// (firmware/model_adapter.hpp), with the MCU's capacities, so that the images
// fly Tiger (`sextant pil --problem tiger`) and `sextant run --problem tiger
// --profile mcu` flies the same settings in process: the same seed gives the
// same actions on x86, aarch64 and the Cortex-M7.
#include <cstddef>
#include <cstdint>

#include "sextant/base/random.hpp"
#include "sextant/firmware/mission_config.hpp"
#include "sextant/firmware/model_firmware.hpp"
#include "sextant/firmware/profile.hpp"
#include "sextant/sparse/profile_mcu.hpp"
#include "sextant/tiger/tiger_model.hpp"

namespace sextant::tiger {

// b0 uniform: particle i of the initial belief is the side of draw i.
struct UniformTiger {
  int operator()(const RandomStream& stream, std::uint32_t i) const { return static_cast<int>(stream.below(i, 2)); }
};

// MCU: the beacon mcu profile's settings (32 filter particles, the adaptive
// planner with depth 2, C = 8, N = 16, 50 iterations) within McuProfile.
struct McuFirmware : firmware::AdaptiveModelFirmware<TigerModel, UniformTiger, sparse::McuProfile> {
  static constexpr firmware::MissionConfig config() {
    firmware::MissionConfig c;
    c.filter_particles = 32;
    c.planner.depth = 2;
    c.planner.obs_samples = 8;
    c.planner.particles = 16;
    c.planner.max_iterations = 50;
    return c;
  }
};
static_assert(firmware::settings_fit<McuFirmware>());

}  // namespace sextant::tiger
