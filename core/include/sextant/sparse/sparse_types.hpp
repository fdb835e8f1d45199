#pragma once
// Parameters and results of the sparse-sampling planners (docs/algorithm.md
// sections 4-6). Capacities come from a profile (profile_*.hpp); these are the
// run-time choices within them.
#include <cstdint>

#include "sextant/base/bound_rules.hpp"
#include "sextant/base/iteration_observer.hpp"
#include "sextant/base/outcome.hpp"
#include "sextant/base/status.hpp"
#include "sextant/sparse/theorem3.hpp"

namespace sextant::sparse {

// The shared choices (base/bound_rules.hpp), outcomes (base/outcome.hpp) and
// iteration observer (base/iteration_observer.hpp), under their names in this
// namespace.
using sextant::IterationObserver;
using sextant::IterationReport;
using sextant::LbRule;
using sextant::Outcome;
using sextant::Strategy;
using sextant::to_string;

// The sparse planners' words for how a session ended, as `sextant plan`,
// `run` and `bench sparse` print them (docs/cli.md). The full planner ends
// with complete or deadline; the adaptive one with separated, tie,
// iteration_budget, deadline, pool_exhausted or stored_depth_limit; neither
// with invalid (invalid parameters are a Status).
constexpr const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::complete: return "complete";
    case Outcome::separated: return "separated";
    case Outcome::tie: return "tie";
    case Outcome::iteration_budget: return "iteration budget";
    case Outcome::deadline: return "deadline";
    case Outcome::pool_exhausted: return "pool exhausted";
    case Outcome::stored_depth_limit: return "stored depth limit";
    case Outcome::invalid: return "invalid options";
  }
  return "unknown";
}

struct SparseParams {
  int depth = 3;         // d: observation levels below the root
  int obs_samples = 50;  // C (the paper's K): children per propagated node
  // N: particles of every particle set in the tree (the root belief is
  // resampled to N when it holds a different number).
  int particles = 50;
  // The defaults are this project's (docs/benchmarks.md measures both); the
  // paper's experiments are strategy random, fraction 0.15, original depth 0.
  Strategy strategy = Strategy::gap;
  double initial_original_fraction = 0.0;
  // Propagated nodes at depths < this start original as well (0: none). With
  // the certified rule a root action's lower bound stays at the worst case
  // until its own propagated node is original, and switching a depth-0 node
  // later recomputes a quarter of the tree; starting the root level original
  // costs C * N observation weights per action instead.
  int initial_original_depth = 1;
  int switch_per_iteration = 5;
  LbRule lb_rule = LbRule::certified;
  int max_iterations = 1000;
  // false: keep refining after the actions separate, until no switchable node
  // is left (tests, and plots of the bounds converging).
  bool stop_at_separation = true;
  // Posterior nodes at depths < stored_depth are kept in the pool (their
  // propagated nodes can be switched); deeper ones are recomputed. 0 = as deep
  // as the profile allows (min(depth, Profile::kMaxStoredDepth)). With a
  // state-only reward the posteriors at depth d - 1 are never stored: their
  // propagated nodes are at the deepest level, which is never switched.
  int stored_depth = 0;
  // At the deepest level of a state-only reward, replace the C sampled children
  // of an original propagated node by the weighted mean reward of its N
  // propagated particles (an exact identity in expectation: E_z r(b_z) = r(b^-)).
  // An estimator change that speeds up the full planner too; off by default.
  bool leaf_expectation = false;
  std::uint64_t seed = 1;
  // Confidence for the reported Theorem 3 guarantee.
  double guarantee_confidence = 0.95;
};

// Root bounds after one iteration of the adaptive planner (iteration 0 is the
// initial topology; tau_O when the initial fraction is 0).
template <int MaxActions>
struct IterationRecord {
  double ub[MaxActions] = {};
  double lb[MaxActions] = {};
  std::uint64_t original_nodes = 0;
};

template <int MaxActions>
struct SparseResult {
  Status status = Status::ok;  // invalid_argument, deadline_reached, budget_exhausted, capacity_exceeded
  Outcome outcome = Outcome::complete;
  int num_actions = 0;
  int action = 0;
  bool certified = false;
  double regret_bound = 0.0;  // max_{a != action} ub(a) - lb(action); < 0 when certified
  // full planner: its estimates; adaptive: midpoint of the final bounds;
  // focused: its estimate of the full planner's value (not a bound)
  double q[MaxActions] = {};
  double ub[MaxActions] = {};
  double lb[MaxActions] = {};
  bool bounds_valid = true;  // false when the deadline hit before the first evaluation finished
  int iterations = 0;        // refinement iterations after iteration 0
  std::uint64_t original_nodes = 0;
  std::uint64_t total_nodes = 0;  // propagated nodes in the tree
  std::uint64_t stored_nodes = 0;
  bool pool_exhausted = false;
  Theorem3Guarantee guarantee{};
};

}  // namespace sextant::sparse
