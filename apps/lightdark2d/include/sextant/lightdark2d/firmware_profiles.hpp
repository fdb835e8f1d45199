#pragma once
// LightDark2D's firmware profile: the model with its frontier policies on the
// generic model adapter (firmware/model_adapter.hpp; the reading is the
// model's Observation, 24 bytes), with the MCU's capacities, so that the
// images fly it (`sextant pil --problem lightdark2d-policies`) and `sextant
// run --problem lightdark2d-policies --profile mcu` flies the same settings in
// process. The policies are what makes the problem solvable within a short
// tree (docs/lightdark2d.md), so the image plans with them.
#include <cstddef>

#include "sextant/firmware/mission_config.hpp"
#include "sextant/firmware/model_firmware.hpp"
#include "sextant/firmware/profile.hpp"
#include "sextant/lightdark2d/frontier_policies.hpp"
#include "sextant/lightdark2d/lightdark2d.hpp"
#include "sextant/sparse/profile_mcu.hpp"

namespace sextant::lightdark2d {

// MCU: the adaptive planner with depth 2 (the policies look beyond it),
// C = 8, N = 32 (McuProfile's most), 100 iterations. The filter holds more
// particles than the planner draws (firmware/profile.hpp): the motion noise
// is small, so a filter of 32 would run out of distinct positions after a
// sharp reading in the light.
struct McuFirmware : firmware::AdaptiveModelFirmware<LightDark2DWithFrontierPolicies, StartDraw, sparse::McuProfile> {
  static constexpr std::size_t kMaxFilterParticles = 256;

  static constexpr firmware::MissionConfig config() {
    firmware::MissionConfig c;
    c.filter_particles = static_cast<int>(kMaxFilterParticles);  // the filter runs full
    c.planner.depth = 2;
    c.planner.obs_samples = 8;
    c.planner.particles = 32;
    c.planner.max_iterations = 100;
    return c;
  }
};
static_assert(firmware::settings_fit<McuFirmware>());

}  // namespace sextant::lightdark2d
