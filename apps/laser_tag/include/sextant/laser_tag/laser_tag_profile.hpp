#pragma once
// The planner capacities for Laser Tag: its five actions are one more than
// the default profile's four, and the belief over the opponent's 69 cells
// wants more particles than the default profile's 100 (the filter holds 1000;
// the planners draw their N from it). The rest are the default profile's.
#include <cstddef>

#include "sextant/sparse/profile_limits.hpp"

namespace sextant::laser_tag {

struct LaserTagProfile {
  static constexpr int kMaxDepth = 4;
  static constexpr int kMaxActions = 5;
  static constexpr int kMaxObsSamples = 100;
  static constexpr std::size_t kMaxParticles = 1000;
  static constexpr int kMaxStoredDepth = 3;
  static constexpr std::size_t kMaxPoolNodes = 50000;
  static constexpr int kMaxIterations = 2000;
  static constexpr const char* kName = "laser-tag";
};
static_assert(sparse::fits_sparse_engine<LaserTagProfile>());

}  // namespace sextant::laser_tag
