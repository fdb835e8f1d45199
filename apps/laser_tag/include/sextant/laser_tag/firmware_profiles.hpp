#pragma once
// Laser Tag's firmware profile: the model with its known-opponent frontier
// value on the generic model adapter (firmware/model_adapter.hpp; the reading
// is the eight beams' bytes), on capacities of its own, so that the images
// fly it (`sextant pil --problem laser-tag`) and `sextant run --problem
// laser-tag --profile mcu` flies the same settings in process: the same seed
// gives the same actions on x86, aarch64 and the Cortex-M7.
#include <cstddef>
#include <cstdint>

#include "sextant/base/random.hpp"
#include "sextant/firmware/mission_config.hpp"
#include "sextant/firmware/model_firmware.hpp"
#include "sextant/firmware/profile.hpp"
#include "sextant/laser_tag/laser_tag_model.hpp"
#include "sextant/sparse/profile_limits.hpp"

namespace sextant::laser_tag {

// The start of a mission with seed s: the robot's cell a function of the
// seed alone (the robot knows it, so the truth and every particle of its
// belief share it, on the host and on a board given the same seed), the
// opponent's cell draw i of the stream given: draw 0 of the world's stream
// is the true opponent, the draws of the filter's stream its belief.
struct StartDraw {
  static constexpr std::uint64_t kRobotKey = 0x1A5E7A6ull;
  State operator()(const RandomStream& stream, std::uint32_t i) const {
    const RandomStream robot(stream.seed(), kRobotKey, Purpose::world);
    const Cell r = LaserTagModel::free_cell(static_cast<int>(robot.below(0, kFreeCells)));
    const Cell o = LaserTagModel::free_cell(static_cast<int>(stream.below(i, kFreeCells)));
    State x;
    x.rx = static_cast<std::uint8_t>(r.x);
    x.ry = static_cast<std::uint8_t>(r.y);
    x.ox = static_cast<std::uint8_t>(o.x);
    x.oy = static_cast<std::uint8_t>(o.y);
    return x;
  }
};

// The capacities of the MCU's tree: depth 2, 5 actions, 8 observation
// samples, 64 particles; the stored tree is the root and its 5 x 8
// posteriors.
struct LaserTagMcuProfile {
  static constexpr int kMaxDepth = 2;
  static constexpr int kMaxActions = kActions;
  static constexpr int kMaxObsSamples = 8;
  static constexpr std::size_t kMaxParticles = 64;
  static constexpr int kMaxStoredDepth = 2;
  static constexpr std::size_t kMaxPoolNodes = 64;
  static constexpr int kMaxIterations = 200;
  static constexpr const char* kName = "laser-tag-mcu";
};
static_assert(sparse::fits_sparse_engine<LaserTagMcuProfile>());

// MCU: the adaptive planner with d = 2, C = 8, N = 64 and at most 200
// iterations, and a filter of 200 particles over the opponent's cell (the
// suite's N), which the planner draws its 64 from.
struct McuFirmware : firmware::AdaptiveModelFirmware<LaserTagWithKnownValue, StartDraw, LaserTagMcuProfile> {
  static constexpr std::size_t kMaxFilterParticles = 200;

  static constexpr firmware::MissionConfig config() {
    firmware::MissionConfig c;
    c.filter_particles = 200;
    c.planner.depth = 2;
    c.planner.obs_samples = 8;
    c.planner.particles = 64;
    c.planner.max_iterations = 200;
    return c;
  }
};
static_assert(firmware::settings_fit<McuFirmware>());

}  // namespace sextant::laser_tag
