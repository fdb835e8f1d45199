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
  static_assert(Profile::max_states >= 1, "max_states: a model needs one state");
  static_assert(Profile::max_actions >= 1, "max_actions: a model needs one action");
  static_assert(Profile::max_actions <= std::numeric_limits<std::int16_t>::max(),
                "max_actions: PropagatedNode::action is 16-bit, at most 32767");
  static_assert(Profile::max_depth >= 0, "max_depth: L >= 0");
  static_assert(Profile::max_depth <= std::numeric_limits<std::uint8_t>::max(),
                "max_depth: PosteriorNode::depth is 8-bit, at most 255");
  static_assert(Profile::posterior_nodes >= 1 && Profile::posterior_nodes < Handle::kInvalid,
                "posterior_nodes: the root needs a slot, and handles are 32-bit");
  static_assert(Profile::propagated_nodes >= 1 && Profile::propagated_nodes < Handle::kInvalid,
                "propagated_nodes: handles (and Candidate::prop) are 32-bit");
  static_assert(Profile::max_switch_per_iteration >= 1,
                "max_switch_per_iteration: the per-iteration switch list needs one entry");
  return true;
}

// The host tool: problems up to 256 states, trees of about half a million
// stored posterior nodes (the paper's Experiment 1 at L = 4 needs 66 thousand).
struct HostProfile {
  static constexpr int max_states = 256;
  static constexpr int max_actions = 32;
  static constexpr int max_depth = 12;
  static constexpr std::size_t posterior_nodes = std::size_t{1} << 19;
  static constexpr std::size_t propagated_nodes = std::size_t{1} << 20;
  static constexpr int max_switch_per_iteration = 256;
};
static_assert(fits_exact_planner<HostProfile>());

// Unit and property tests: small problems, a workspace of about 1.2 MB that
// also fits the 4 MiB RAM of the emulated Cortex-M7 board.
struct TestProfile {
  static constexpr int max_states = 16;
  static constexpr int max_actions = 8;
  static constexpr int max_depth = 8;
  static constexpr std::size_t posterior_nodes = std::size_t{1} << 13;
  static constexpr std::size_t propagated_nodes = std::size_t{1} << 14;
  static constexpr int max_switch_per_iteration = 64;
};
static_assert(fits_exact_planner<TestProfile>());

}  // namespace sextant::exact
