// The baselines of core's sextant/baseline/ on Tiger, where their choices are
// known: the random policy's frequencies, the open-loop sequence and its
// value from a known tiger, QMDP's listen-or-open choices. None allocates.
#include <doctest/doctest.h>

#include <cmath>

#include "alloc_guard.hpp"
#include "sextant/baseline/open_loop.hpp"
#include "sextant/baseline/qmdp_greedy.hpp"
#include "sextant/baseline/random_policy.hpp"
#include "sextant/sparse/profile_default.hpp"
#include "sextant/tiger/tiger_model.hpp"

using namespace sextant;
using namespace sextant::tiger;
using Profile = sparse::DefaultProfile;
using Belief = sparse::ParticleBelief<int, Profile::kMaxParticles>;

namespace {
Belief belief_of(int left, int right) {
  Belief b;
  b.set_size(static_cast<std::size_t>(left) + static_cast<std::size_t>(right));
  for (int i = 0; i < left + right; ++i) {
    b.state(static_cast<std::size_t>(i)) = i < left ? kTigerLeft : kTigerRight;
    b.set_log_weight(static_cast<std::size_t>(i), 0.0);
  }
  (void)b.normalise();
  return b;
}
}  // namespace

TEST_CASE("random policy: each action about a third of the time, the same per seed") {
  baseline::RandomPolicy<TigerModel, Profile> policy;
  const TigerModel m;
  const Belief b = belief_of(5, 5);
  const NoDeadline none;
  int counts[3] = {};
  sparse::SparseParams p;
  for (std::uint64_t seed = 1; seed <= 3000; ++seed) {
    p.seed = seed;
    const auto r = policy.plan(m, b, p, none);
    REQUIRE(r.action >= 0);
    REQUIRE(r.action < 3);
    ++counts[r.action];
    CHECK(policy.plan(m, b, p, none).action == r.action);
  }
  for (const int c : counts) CHECK(std::abs(c - 1000) < 100);  // 4 standard deviations
}

TEST_CASE("open-loop: from a known tiger-left it opens right, then listens; the value is exact") {
  baseline::OpenLoopPolicy<TigerModel, Profile> policy;
  const TigerModel m;
  const NoDeadline none;
  const sparse::SparseParams p;
  const int length = baseline::open_loop_length(3);
  CHECK(length == 7);  // 3^7 = 2187 <= 4096 < 3^8
  const Belief left = belief_of(20, 0);
  policy.reset();
  {
    test::AllocationGuard guard;
    CHECK(policy.plan(m, left, p, none).action == kOpenRight);
    CHECK(guard.allocations() == 0);
  }
  // After a door the tiger is anywhere: listening (-1) beats opening (-45 on average).
  double expected = 10.0, g = 1.0;
  for (int t = 1; t < length; ++t) {
    g *= m.discount();
    expected -= g;
    CHECK(policy.plan(m, left, p, none).action == kListen);
  }
  CHECK(std::fabs(policy.chosen_value() - expected) < 1e-9);
  // The sequence is spent: the next call chooses again, from the belief it is given.
  const Belief right = belief_of(0, 20);
  CHECK(policy.plan(m, right, p, none).action == kOpenLeft);
}

TEST_CASE("QMDP greedy: listens under the uniform belief, opens the other door when the tiger is known") {
  baseline::QmdpGreedyPolicy<TigerModel, Profile> policy;
  const TigerModel m;
  const NoDeadline none;
  sparse::SparseParams p;
  p.depth = 3;
  test::AllocationGuard guard;
  CHECK(policy.plan(m, belief_of(10, 10), p, none).action == kListen);
  CHECK(policy.plan(m, belief_of(10, 0), p, none).action == kOpenRight);
  CHECK(policy.plan(m, belief_of(0, 10), p, none).action == kOpenLeft);
  // Q(listen) under the uniform belief is -1 + gamma V(x): V is the known-tiger value, positive.
  const auto r = policy.plan(m, belief_of(10, 10), p, none);
  CHECK(r.q[kListen] > r.q[kOpenLeft]);
  CHECK(r.q[kListen] > 0.0);
  CHECK(guard.allocations() == 0);
}
