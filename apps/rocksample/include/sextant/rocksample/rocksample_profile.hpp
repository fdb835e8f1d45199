#pragma once
// The planner capacities for RockSample: its action sets (13 for (7, 8), 16
// for (11, 11)) are larger than the default profile's 4, and its filter holds
// the exact initial belief, one particle per rock configuration (256 and
// 2048). It takes up to 4000 observation samples per propagated node: a
// check's value is a difference of two expectations over its reading, which
// few samples estimate too roughly to rank it against a move (the suite's
// returns rise from C = 250 to 1000 to 4000: docs/rocksample.md), and the
// leaf memo (sparse/leaf_memo.hpp) computes at most two leaves of a check
// whatever C. The pool (70000 nodes, each holding 16 actions' bounds) stores
// the adaptive planner's depth-1 tree at C = 4000 with 16 actions.
#include <cstddef>

#include "sextant/sparse/profile_limits.hpp"

namespace sextant::rocksample {

struct RockSampleProfile {
  static constexpr int kMaxDepth = 4;
  static constexpr int kMaxActions = 16;
  static constexpr int kMaxObsSamples = 4000;
  static constexpr std::size_t kMaxParticles = 2048;
  static constexpr int kMaxStoredDepth = 3;
  static constexpr std::size_t kMaxPoolNodes = 70000;
  static constexpr int kMaxIterations = 2000;
  static constexpr const char* kName = "rocksample";
};
static_assert(sparse::fits_sparse_engine<RockSampleProfile>());

}  // namespace sextant::rocksample
