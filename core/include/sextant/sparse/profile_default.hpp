#pragma once
// The default (host / onboard computer) capacities of the sparse-sampling
// planners: the paper's experiments fit (d = 3, C = N <= 100, |A| <= 4, the
// whole tree above the leaves stored for d = 3, C = 50, |A| = 4).
#include <cstddef>

#include "sextant/sparse/profile_limits.hpp"

namespace sextant::sparse {

struct DefaultProfile {
  static constexpr int kMaxDepth = 4;
  static constexpr int kMaxActions = 4;
  static constexpr int kMaxObsSamples = 100;
  static constexpr std::size_t kMaxParticles = 100;
  static constexpr int kMaxStoredDepth = 3;
  static constexpr std::size_t kMaxPoolNodes = 50000;  // 1 + 200 + 40000 for d = 3, C = 50, |A| = 4
  static constexpr int kMaxIterations = 2000;
  static constexpr const char* kName = "default";
};
static_assert(fits_sparse_engine<DefaultProfile>());

}  // namespace sextant::sparse
