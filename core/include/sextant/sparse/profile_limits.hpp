#pragma once
// The limits the sparse-sampling engine and planners put on a profile's
// capacities: fixed-width fields and fixed-size arrays that a larger profile
// would overflow silently. Every profile header asserts
// fits_sparse_engine<Profile>() next to its definition, and the engine asserts
// it for any profile (tests define their own), so a profile past a limit does
// not compile, with the limit named.
#include <cstddef>
#include <cstdint>
#include <limits>

#include "sextant/base/pool.hpp"

namespace sextant::sparse {

// SparseEngine::Level::pick holds particle indices as std::uint16_t.
inline constexpr std::size_t kPickParticleLimit = std::size_t{std::numeric_limits<std::uint16_t>::max()} + 1;
// AdaptiveSparsePlanner::TreeNode::beta_mask has one bit per action (std::uint8_t
// up to 8 actions, std::uint16_t above); root_action and parent_action are
// std::uint8_t.
inline constexpr int kBetaMaskActionLimit = 16;
// AdaptiveSparsePlanner::TreeNode::depth is std::uint8_t.
inline constexpr int kTreeNodeDepthLimit = std::numeric_limits<std::uint8_t>::max();
// Stored nodes are addressed by 32-bit handles (Handle::kInvalid is reserved).
inline constexpr std::uint64_t kPoolHandleLimit = Handle::kInvalid;

template <typename Profile>
constexpr bool fits_sparse_engine() {
  static_assert(Profile::kMaxParticles >= 1, "kMaxParticles: a particle set needs room for one particle");
  static_assert(Profile::kMaxParticles <= kPickParticleLimit,
                "kMaxParticles: SparseEngine::Level::pick is 16-bit, at most 65536 particles");
  static_assert(Profile::kMaxActions >= 1, "kMaxActions: a planner needs one action");
  static_assert(Profile::kMaxActions <= kBetaMaskActionLimit,
                "kMaxActions: AdaptiveSparsePlanner's beta_mask holds 16 actions (one bit each)");
  static_assert(Profile::kMaxDepth >= 1, "kMaxDepth: the tree needs one observation level");
  static_assert(Profile::kMaxDepth <= kTreeNodeDepthLimit, "kMaxDepth: TreeNode::depth is 8-bit, at most 255");
  static_assert(Profile::kMaxStoredDepth >= 0 && Profile::kMaxStoredDepth <= Profile::kMaxDepth,
                "kMaxStoredDepth: at most kMaxDepth (the stored tree is part of the tree)");
  static_assert(Profile::kMaxObsSamples >= 1, "kMaxObsSamples: a propagated node needs one child");
  static_assert(Profile::kMaxPoolNodes >= 1 && Profile::kMaxPoolNodes < kPoolHandleLimit,
                "kMaxPoolNodes: the root needs a slot, and handles are 32-bit");
  static_assert(Profile::kMaxIterations >= 0, "kMaxIterations: the iteration records hold kMaxIterations + 1 entries");
  return true;
}

}  // namespace sextant::sparse
