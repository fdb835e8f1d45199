#pragma once
// Compile-time capacities of the adaptive exact planner, one struct per build
// profile (TinyMPC's "one configuration header per profile"). The whole
// planner workspace is sized by these; sizeof(AdaptiveExactPlanner<P>) is its
// memory.
#include <cstddef>

namespace sextant::exact {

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

}  // namespace sextant::exact
