#pragma once
// The planner capacities for precise beacon navigation: its 9 actions are
// more than the default profile's 4 (the adaptive and focused planners keep
// a 16-bit action mask above 8); the other capacities are the default
// profile's (d <= 4, C <= 100, N <= 100, a pool of 50000 nodes).
#include <cstddef>

#include "sextant/sparse/profile_limits.hpp"

namespace sextant::precise_beacon {

struct PreciseBeaconProfile {
  static constexpr int kMaxDepth = 4;
  static constexpr int kMaxActions = 9;
  static constexpr int kMaxObsSamples = 100;
  static constexpr std::size_t kMaxParticles = 100;
  static constexpr int kMaxStoredDepth = 3;
  static constexpr std::size_t kMaxPoolNodes = 50000;
  static constexpr int kMaxIterations = 2000;
  static constexpr const char* kName = "precise-beacon";
};
static_assert(sparse::fits_sparse_engine<PreciseBeaconProfile>());

}  // namespace sextant::precise_beacon
