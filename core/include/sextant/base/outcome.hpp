#pragma once
// How a planning session ended, for every planner (docs/algorithm.md section
// 4). One enum, so that code that handles both planner families (reports,
// benchmarks, tests) compares the same values.
//
// Each family keeps its own words for them (exact::to_string in
// pomdp/exact_adaptive_types.hpp, sparse::to_string in sparse/sparse_types.hpp):
// `sextant exact` and `sextant plan` print different words for the same
// outcome ("certified" and "separated", "node pool exhausted" and "pool
// exhausted", ...), and scripts read them (docs/cli.md). There is no
// to_string(Outcome) in this namespace, so an unqualified call does not
// compile instead of picking one family's words silently.
#include <cstdint>

namespace sextant {

enum class Outcome : std::uint8_t {
  complete,            // the full sparse planner evaluated the whole tree
  separated,           // one root action's lb is above every other's ub (certified under LbRule::certified or blind)
  tie,                 // tau_Z reached, or the bounds exact, and two actions share the best value
  iteration_budget,    // max_iterations used up first
  deadline,            // the deadline expired first
  pool_exhausted,      // no switch could be made because the node pool was full
  stored_depth_limit,  // sparse: no switchable node left above the stored depth
  invalid,             // exact: the options or the model did not fit the planner
};

}  // namespace sextant
