#pragma once
// Options and results of the adaptive exact planner
// (docs/algorithm.md sections 2-5 and 7).
#include <cstddef>
#include <cstdint>

#include "sextant/base/bound_rules.hpp"
#include "sextant/base/iteration_observer.hpp"
#include "sextant/base/outcome.hpp"
#include "sextant/base/status.hpp"

namespace sextant::exact {

// The shared choices (base/bound_rules.hpp), outcomes (base/outcome.hpp) and
// iteration observer (base/iteration_observer.hpp), under their names in this
// namespace.
using sextant::IterationObserver;
using sextant::IterationReport;
using sextant::LbRule;
using sextant::Outcome;
using sextant::Strategy;
using sextant::to_string;

struct AdaptiveOptions {
  int depth = 2;  // L: observation levels below the root
  Strategy strategy = Strategy::gap;
  // Probability that a propagated node reached by an all-original path starts
  // original. 0 starts at tau_O (the QMDP-like bound), 1 at tau_Z.
  double initial_original_fraction = 0.0;
  int switch_per_iteration = 5;
  LbRule lb_rule = LbRule::certified;
  int max_iterations = 1000000;
  // Posterior nodes are stored down to this depth; below it subtrees are
  // recomputed on demand (section 7). Negative: depth - 1, the default, since
  // the deepest level is cheap to recompute and the most numerous.
  int stored_depth = -1;
  std::uint64_t seed = 1;
  // Tests set false to refine all the way to tau_Z.
  bool stop_when_certified = true;
};

// The exact planner's words for why planning stopped, as `sextant exact`
// prints them (docs/cli.md). It ends with separated (called "certified" here:
// one root action provably optimal), tie, iteration_budget, deadline,
// pool_exhausted or invalid; never complete or stored_depth_limit.
constexpr const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::complete: return "complete";
    case Outcome::separated: return "certified";
    case Outcome::tie: return "tie";
    case Outcome::iteration_budget: return "iteration budget exhausted";
    case Outcome::deadline: return "deadline reached";
    case Outcome::pool_exhausted: return "node pool exhausted";
    case Outcome::stored_depth_limit: return "stored depth limit";
    case Outcome::invalid: return "invalid options";
  }
  return "unknown";
}

struct AdaptiveResult {
  int action = 0;          // certified action, or the one with the highest lb
  bool certified = false;  // lb(action) > ub(a) for every other a
  Outcome outcome = Outcome::invalid;
  double regret_bound = 0.0;       // max_{a != action} ub(a) - lb(action); < 0 when certified
  int iterations = 0;              // refinement iterations after the initial topology
  std::size_t original_nodes = 0;  // propagated nodes with beta = 1
  std::size_t stored_posterior_nodes = 0;
  std::size_t stored_propagated_nodes = 0;
  // True when some switch was not made because the pool was full.
  bool capacity_limited = false;
};

// Where a propagated node sits, for choosing its initial beta.
struct PropagatedSite {
  std::uint64_t key = 0;  // a hash of the path from the root
  int depth = 0;          // depth of its posterior node
  int action = 0;
  bool informed = false;  // some simplified node lies on the path above it
};

// The initial topology: decides beta of each propagated node as it is built.
class TopologyInit {
 public:
  virtual ~TopologyInit() = default;
  [[nodiscard]] virtual bool original(const PropagatedSite& site) const = 0;
  // False when original() is false for every informed site: then simplified
  // subtrees are not built at all (their values come from tables).
  [[nodiscard]] virtual bool originals_below_simplified() const = 0;
};

}  // namespace sextant::exact
