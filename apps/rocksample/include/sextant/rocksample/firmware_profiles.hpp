#pragma once
// RockSample(7, 8)'s firmware profile: the model with its tours at the leaves
// (tour_family.hpp) on the generic model adapter (firmware/model_adapter.hpp;
// the reading is the check's answer, an int), on capacities of its own, so
// that the images fly it (`sextant pil --problem rocksample-tours`) and
// `sextant run --problem rocksample-tours --profile mcu` flies the same
// settings in process. The filter starts from the exact initial belief, one
// particle per rock configuration, as `run` does.
#include <cstddef>
#include <cstdint>

#include "sextant/base/random.hpp"
#include "sextant/firmware/mission_config.hpp"
#include "sextant/firmware/model_firmware.hpp"
#include "sextant/firmware/profile.hpp"
#include "sextant/rocksample/rocksample_map.hpp"
#include "sextant/rocksample/rocksample_model.hpp"
#include "sextant/rocksample/tour_family.hpp"
#include "sextant/sparse/profile_limits.hpp"

namespace sextant::rocksample {

// RockSample(7, 8) with the west-to-east tours (tour_family.hpp), on the
// standard map: what an image holds must be default-constructible. The tours
// in any order take 2^(K + 1) = 512 times the terms per leaf; the image keeps
// the family whose sessions are measured within the M7's instruction budget
// (docs/targets.md).
struct RockSample78ToursOnMap : RockSample78WestToEastTours {
  RockSample78ToursOnMap() : RockSample78WestToEastTours(kMap78) {}
};

inline constexpr std::uint32_t kConfigurations78 = 1u << RockSample78Tours::kRocks;

// Particle i of the initial belief: the robot at the start cell, the rocks
// of configuration i (the stream is not needed: the belief is exact).
struct ConfigurationDraw78 {
  State operator()(const RandomStream&, std::uint32_t i) const { return configuration_particle(kMap78, i); }
};

// The capacities for the tours' setting: a tree of depth 1 (the tours look
// beyond it, and a deeper tree gains nothing with them: docs/rocksample.md),
// up to 1000 observation samples and the 256 particles of the exact belief,
// 13 actions. The tree is the root and its leaves, so the pool holds little.
struct RockSampleMcuProfile {
  static constexpr int kMaxDepth = 1;
  static constexpr int kMaxActions = 13;
  static constexpr int kMaxObsSamples = 1000;
  static constexpr std::size_t kMaxParticles = kConfigurations78;
  static constexpr int kMaxStoredDepth = 1;
  static constexpr std::size_t kMaxPoolNodes = 64;
  static constexpr int kMaxIterations = 200;
  static constexpr const char* kName = "rocksample-mcu";
};
static_assert(sparse::fits_sparse_engine<RockSampleMcuProfile>());

// MCU: the adaptive planner with d = 1, C = 1000 on the exact belief
// (N = 256; the suite's "+t" rows), 200 iterations, and a filter of the 256
// configurations. Of a node's 1000 leaves at most two are computed (a move
// observes "none", a check one of two readings; sparse/leaf_memo.hpp), so a
// session takes under ten million instructions on the M7 (docs/rocksample.md,
// "On the boards").
struct McuFirmware
    : firmware::AdaptiveModelFirmware<RockSample78ToursOnMap, ConfigurationDraw78, RockSampleMcuProfile> {
  static constexpr std::size_t kMaxFilterParticles = kConfigurations78;

  static constexpr firmware::MissionConfig config() {
    firmware::MissionConfig c;
    c.filter_particles = static_cast<int>(kConfigurations78);
    c.planner.depth = 1;
    c.planner.obs_samples = 1000;
    c.planner.particles = static_cast<int>(kConfigurations78);
    c.planner.max_iterations = 200;
    return c;
  }
};
static_assert(firmware::settings_fit<McuFirmware>());

}  // namespace sextant::rocksample
