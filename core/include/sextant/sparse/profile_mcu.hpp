#pragma once
// The MCU-sized capacities (Cortex-M7 with 512 KiB of RAM): fewer particles
// and samples, a small pool storing the tree down to depth 2. The planner
// workspace for the beacon model must stay well below 512 KiB (asserted in
// tests/core/test_sparse_memory.cpp).
#include <cstddef>

#include "sextant/sparse/profile_limits.hpp"

namespace sextant::sparse {

struct McuProfile {
  static constexpr int kMaxDepth = 3;
  static constexpr int kMaxActions = 4;
  static constexpr int kMaxObsSamples = 16;
  static constexpr std::size_t kMaxParticles = 32;
  static constexpr int kMaxStoredDepth = 2;
  static constexpr std::size_t kMaxPoolNodes = 600;  // 1 + 4 * 16 = 65 at stored depth 2; room for 8 actions' worth
  static constexpr int kMaxIterations = 200;
  static constexpr const char* kName = "mcu";
};
static_assert(fits_sparse_engine<McuProfile>());

}  // namespace sextant::sparse
