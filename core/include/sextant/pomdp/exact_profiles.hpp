#pragma once
// Compile-time capacities of the adaptive exact planner, one struct per build
// profile (TinyMPC's "one configuration header per profile"). The whole
// planner workspace is sized by these; sizeof(AdaptiveExactPlanner<P>) is its
// memory.
#include <cstddef>
#include <cstdint>
#include <limits>

#include "sextant/base/pool.hpp"

namespace sextant::exact {

// The limits the planner's fixed-width fields put on a profile; asserted for
// each profile below and by the planner for any profile, with the limit named.
template <typename Profile>
constexpr bool fits_exact_planner() {
  static_assert(Profile::kMaxStates >= 1, "kMaxStates: a model needs one state");
  static_assert(Profile::kMaxActions >= 1, "kMaxActions: a model needs one action");
  static_assert(Profile::kMaxActions <= std::numeric_limits<std::int16_t>::max(),
                "kMaxActions: PropagatedNode::action is 16-bit, at most 32767");
  static_assert(Profile::kMaxDepth >= 0, "kMaxDepth: L >= 0");
  static_assert(Profile::kMaxDepth <= std::numeric_limits<std::uint8_t>::max(),
                "kMaxDepth: PosteriorNode::depth is 8-bit, at most 255");
  static_assert(Profile::kMaxPosteriorNodes >= 1 && Profile::kMaxPosteriorNodes < Handle::kInvalid,
                "kMaxPosteriorNodes: the root needs a slot, and handles are 32-bit");
  static_assert(Profile::kMaxPropagatedNodes >= 1 && Profile::kMaxPropagatedNodes < Handle::kInvalid,
                "kMaxPropagatedNodes: handles (and Candidate::prop) are 32-bit");
  static_assert(Profile::kMaxSwitchPerIteration >= 1,
                "kMaxSwitchPerIteration: the per-iteration switch list needs one entry");
  return true;
}

// The host tool: problems up to 256 states, trees of about half a million
// stored posterior nodes (the paper's Experiment 1 at L = 4 needs 66 thousand).
struct HostProfile {
  static constexpr int kMaxStates = 256;
  static constexpr int kMaxActions = 32;
  static constexpr int kMaxDepth = 12;
  static constexpr std::size_t kMaxPosteriorNodes = std::size_t{1} << 19;
  static constexpr std::size_t kMaxPropagatedNodes = std::size_t{1} << 20;
  static constexpr int kMaxSwitchPerIteration = 256;
};
static_assert(fits_exact_planner<HostProfile>());

// Unit and property tests: small problems, a workspace of about 1.2 MB that
// also fits the 4 MiB RAM of the emulated Cortex-M7 board.
struct TestProfile {
  static constexpr int kMaxStates = 16;
  static constexpr int kMaxActions = 8;
  static constexpr int kMaxDepth = 8;
  static constexpr std::size_t kMaxPosteriorNodes = std::size_t{1} << 13;
  static constexpr std::size_t kMaxPropagatedNodes = std::size_t{1} << 14;
  static constexpr int kMaxSwitchPerIteration = 64;
};
static_assert(fits_exact_planner<TestProfile>());

}  // namespace sextant::exact
