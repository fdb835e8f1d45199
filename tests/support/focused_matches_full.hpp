#pragma once
// The focused sparse planner against the full one on the same samples (same
// C, N, d and seed): its bounds bracket the full planner's Q, a certified
// action is the full planner's argmax, a session not cut short ends
// certified, the regret bound is the bounds', and planning allocates nothing.
// For the core's models (tests/core/test_sparse_focused.cpp) and the
// applications' models with leaf options (tests/apps).
#include <doctest/doctest.h>

#include <cmath>

#include "alloc_guard.hpp"
#include "countdown_deadline.hpp"
#include "sextant/base/deadline.hpp"
#include "sextant/base/outcome.hpp"
#include "sextant/base/status.hpp"
#include "sextant/sparse/sparse_types.hpp"

namespace sextant::test {

struct Tally {
  int sessions = 0, certified = 0, deadline = 0;
};

// One session of each planner on the same samples; the invariants.
template <typename Focused, typename Full, typename Model, typename Belief>
void check_against_full(Focused& focused, Full& full, const Model& model, const Belief& root,
                        const sparse::SparseParams& p, const Deadline& deadline, Tally& tally) {
  const typename Full::Result f = full.plan(model, root, p);
  REQUIRE(f.outcome == Outcome::complete);
  typename Focused::Result r;
  {
    test::AllocationGuard guard;
    r = focused.plan(model, root, p, deadline);
    CHECK(guard.allocations() == 0);
  }
  REQUIRE(r.status != Status::invalid_argument);
  ++tally.sessions;
  tally.certified += r.certified ? 1 : 0;
  tally.deadline += r.outcome == Outcome::deadline ? 1 : 0;
  for (int a = 0; a < r.num_actions; ++a) {
    INFO("seed " << p.seed << " d=" << p.depth << " action " << a << " (chosen " << r.action << "): lb " << r.lb[a]
                 << " q " << f.q[a] << " estimate " << r.q[a] << " ub " << r.ub[a]);
    CHECK(r.lb[a] <= f.q[a]);
    CHECK(f.q[a] <= r.ub[a]);
    // An uncertified choice, by the estimate, is never an action another provably beats.
    CHECK_FALSE(r.lb[a] > r.ub[r.action]);
    // The estimate lies within the bounds, and is the value where they meet.
    CHECK(r.lb[a] <= r.q[a]);
    CHECK(r.q[a] <= r.ub[a]);
  }
  if (r.certified) CHECK(r.action == f.action);
  // A session that was not cut short ends certified: nothing else stops it
  // while the pool has room.
  if (r.outcome != Outcome::deadline && r.outcome != Outcome::pool_exhausted) CHECK(r.certified);
  // The regret bound is the one the bounds give.
  double rival = -1e300;
  for (int a = 0; a < r.num_actions; ++a) {
    if (a != r.action && r.ub[a] > rival) rival = r.ub[a];
  }
  // (Infinite when a rival's node is still unbounded above: a deadline before its first bound.)
  if (r.num_actions > 1) {
    const double expected = rival - r.lb[r.action];
    if (std::isfinite(expected)) {
      CHECK(r.regret_bound == doctest::Approx(expected));
    } else {
      CHECK(r.regret_bound == expected);
    }
  }
}

}  // namespace sextant::test
