#pragma once
// The planner capacities for RockSample: its action sets (13 for (7, 8), 16
// for (11, 11)) are larger than the default profile's 4, and its filter holds
// the exact initial belief, one particle per rock configuration (256 and
// 2048). The other capacities are the default profile's, with a smaller pool:
// a stored node holds 16 actions' bounds.
#include <cstddef>

#include "sextant/sparse/profile_limits.hpp"

namespace sextant::rocksample {

struct RockSampleProfile {
  static constexpr int kMaxDepth = 4;
  static constexpr int kMaxActions = 16;
  static constexpr int kMaxObsSamples = 100;
  static constexpr std::size_t kMaxParticles = 2048;
  static constexpr int kMaxStoredDepth = 3;
  static constexpr std::size_t kMaxPoolNodes = 20000;
  static constexpr int kMaxIterations = 2000;
  static constexpr const char* kName = "rocksample";
};
static_assert(sparse::fits_sparse_engine<RockSampleProfile>());

}  // namespace sextant::rocksample
