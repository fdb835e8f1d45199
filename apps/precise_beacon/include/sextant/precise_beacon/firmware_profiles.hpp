#pragma once
// Precise beacon navigation's firmware profile: the model on the generic
// model adapter (firmware/model_adapter.hpp; the reading is the model's
// 24-byte Observation), with capacities for a part with 512 KiB of RAM and
// the model's 9 actions, so that the images fly it (`sextant pil --problem
// precise-beacon`) and `sextant run --problem precise-beacon --profile mcu`
// flies the same settings in process.
#include <cstddef>
#include <cstdint>

#include "sextant/base/random.hpp"
#include "sextant/firmware/mission_config.hpp"
#include "sextant/firmware/model_firmware.hpp"
#include "sextant/firmware/profile.hpp"
#include "sextant/precise_beacon/precise_beacon_model.hpp"
#include "sextant/sparse/profile_limits.hpp"

namespace sextant::precise_beacon {

// Draw i of the start belief N((0, 0), 0.4^2 I): the filter's particle i, and
// with the world's stream the true start.
struct StartDraw {
  State operator()(const RandomStream& stream, std::uint32_t i) const {
    const auto n = stream.normal_pair(i);
    State x;
    x.x = kStartX + kStartStd * n[0];
    x.y = kStartY + kStartStd * n[1];
    return x;
  }
};

// The MCU's capacities with room for 9 actions: McuProfile's (depth 3, at
// most 16 observation samples and 32 particles, the tree stored to depth 2)
// but for the action count and the pool. A pool node holds every action's
// children, so McuProfile's 600 nodes would take 485 KB at 9 actions; the
// tree stored to depth 2 is 1 + 9 * 8 = 73 nodes at C = 8 (at most 145 at
// C = 16), and 200 leave room for the nodes the refinement switches.
struct PreciseBeaconMcuProfile {
  static constexpr int kMaxDepth = 3;
  static constexpr int kMaxActions = kNumActions;
  static constexpr int kMaxObsSamples = 16;
  static constexpr std::size_t kMaxParticles = 32;
  static constexpr int kMaxStoredDepth = 2;
  static constexpr std::size_t kMaxPoolNodes = 200;
  static constexpr int kMaxIterations = 200;
  static constexpr const char* kName = "precise-beacon-mcu";
};
static_assert(sparse::fits_sparse_engine<PreciseBeaconMcuProfile>());

// MCU: the adaptive planner with depth 3 (a depth-2 tree does not see the
// gap from the start: docs/precise-beacon.md), C = 4, N = 28, 30
// iterations: the cheapest tree measured that keeps 94% of the goals, a
// median of half the project's 60 M instructions per session on the M7 and
// the longest 4% above it (iteration 0 grows with (9 C)^2; with C = 8 the
// median was 149 M). The filter holds more particles than the planner draws
// (firmware/profile.hpp), 256 at 24 bytes each.
struct McuFirmware : firmware::AdaptiveModelFirmware<PreciseBeaconModel, StartDraw, PreciseBeaconMcuProfile> {
  static constexpr std::size_t kMaxFilterParticles = 256;

  static constexpr firmware::MissionConfig config() {
    firmware::MissionConfig c;
    c.filter_particles = static_cast<int>(kMaxFilterParticles);  // the filter runs full
    c.planner.depth = 3;
    c.planner.obs_samples = 4;
    c.planner.particles = 28;
    c.planner.max_iterations = 30;
    return c;
  }
};
static_assert(firmware::settings_fit<McuFirmware>());

}  // namespace sextant::precise_beacon
