#pragma once
// What both adaptive planners (exact and sparse sampling) tell a caller after
// each refinement iteration. Core knows no clock: the host's observer adds the
// timestamps. One interface for both planners, so that a report, a plot or a
// test watches either the same way.
#include <cstddef>
#include <cstdint>
#include <span>

namespace sextant {

// One iteration's root bounds, one per action (iteration 0: the initial
// topology). The spans point into the planner and are valid during the call.
struct IterationReport {
  int iteration = 0;
  std::span<const double> ub;
  std::span<const double> lb;
  std::uint64_t original_nodes = 0;  // propagated nodes with beta = 1 in the tree
  std::size_t switched = 0;          // nodes switched in this iteration
};

// Called after every iteration, inside the planning call: an observer used on
// a target must not allocate.
class IterationObserver {
 public:
  virtual ~IterationObserver() = default;
  virtual void on_iteration(const IterationReport& report) = 0;
};

}  // namespace sextant
