#pragma once
// The choices both adaptive planners share (exact and sparse sampling): how
// the lower bound is computed and how the topology is refined. One definition,
// so a command line, a test or a benchmark names them the same way for both.
#include <cstdint>

namespace sextant {

// How the topology is refined (docs/algorithm.md section 5).
enum class Strategy : std::uint8_t {
  gap,     // switch the simplified nodes that contribute most to the bound overlap
  random,  // the paper's experiments: random simplified nodes
};

// Which lower bound is computed (docs/algorithm.md section 3).
enum class LbRule : std::uint8_t {
  certified,  // min below the first simplified node: a guaranteed lower bound
  paper,      // the paper's Theorem 2 rule: NOT a lower bound in general
  // Beyond the paper, also a guaranteed lower bound: as certified, but a
  // simplified node reached by an all-original path takes the best value of
  // the blind policies "act, then repeat action a'" (POMDP policies, so their
  // values are at most Q*) instead of the worst policy's value.
  blind,
};

// The paper's experiments start the random strategy with this fraction of
// the propagated nodes original; gap starts at tau_O.
inline constexpr double kPaperInitialOriginalFraction = 0.15;
constexpr double default_initial_original_fraction(Strategy strategy) {
  return strategy == Strategy::random ? kPaperInitialOriginalFraction : 0.0;
}

constexpr const char* to_string(LbRule rule) {
  switch (rule) {
    case LbRule::certified: return "certified";
    case LbRule::paper: return "paper";
    case LbRule::blind: return "blind";
  }
  return "unknown";
}

constexpr const char* to_string(Strategy strategy) {
  switch (strategy) {
    case Strategy::gap: return "gap";
    case Strategy::random: return "random";
  }
  return "unknown";
}

}  // namespace sextant
