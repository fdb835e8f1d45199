#pragma once
// The planner capacities for RockSample: its action sets (13 for (7, 8), 16
// for (11, 11)) are larger than the default profile's 4, and its filter holds
// the exact initial belief, one particle per rock configuration (256 and
// 2048). It takes up to 1000 observation samples per propagated node: a
// check's value is a difference of two expectations over its reading, which
// C = 100 samples estimate too roughly to rank it against a move, and the
// leaf memo (sparse/leaf_memo.hpp) computes at most two leaves of a check
// whatever C. The pool (20000 nodes, each holding 16 actions' bounds) stores
// the adaptive planner's depth-1 tree at C = 1000 with 16 actions.
//
// The problems with the tours at the leaves take four times the samples
// (RockSampleToursProfile): with the tours the suite's returns still rise from
// C = 1000 to C = 4000 (docs/rocksample.md), and a larger C costs the others
// memory and time for nothing (the adaptive planner's pool and the focused
// planner's workspace are sized by C).
#include <cstddef>

#include "sextant/sparse/profile_limits.hpp"

namespace sextant::rocksample {

struct RockSampleProfile {
  static constexpr int kMaxDepth = 4;
  static constexpr int kMaxActions = 16;
  static constexpr int kMaxObsSamples = 1000;
  static constexpr std::size_t kMaxParticles = 2048;
  static constexpr int kMaxStoredDepth = 3;
  static constexpr std::size_t kMaxPoolNodes = 20000;
  static constexpr int kMaxIterations = 2000;
  static constexpr const char* kName = "rocksample";
};
static_assert(sparse::fits_sparse_engine<RockSampleProfile>());

// RockSampleProfile's capacities but for C and the pool.
struct RockSampleToursProfile : RockSampleProfile {
  static constexpr int kMaxObsSamples = 4000;
  static constexpr std::size_t kMaxPoolNodes = 70000;  // the adaptive planner's depth-1 tree at C = 4000
  static constexpr const char* kName = "rocksample-tours";
};
static_assert(sparse::fits_sparse_engine<RockSampleToursProfile>());

}  // namespace sextant::rocksample
