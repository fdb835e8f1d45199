// The adaptive planner at tau_Z (initial original fraction 1: every node
// original, the deepest level included) reproduces the full sparse-sampling
// planner number for number, because both draw every random number from the
// node's key (docs/algorithm.md section 6). Also: the same seed gives the same
// result, and planning allocates nothing.
#include <doctest/doctest.h>

#include <memory>

#include "alloc_guard.hpp"
#include "on_mcu.hpp"
#include "same_value.hpp"
#include "sextant/beacon/scenario.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_default.hpp"
#include "sparse_params.hpp"

using namespace sextant;
using namespace sextant::sparse;
using beacon::BeaconModel;
using beacon::Point2;

namespace {

using Full = FullSparsePlanner<BeaconModel, DefaultProfile>;
using Adaptive = AdaptiveSparsePlanner<BeaconModel, DefaultProfile>;

struct Fixture {
  beacon::Scenario mission = beacon::default_scenario();
  BeaconModel model{mission.model};
  ParticleBelief<Point2, DefaultProfile::kMaxParticles> root;
  std::unique_ptr<Full> full = std::make_unique<Full>();
  std::unique_ptr<Adaptive> adaptive = std::make_unique<Adaptive>();

  explicit Fixture(std::size_t n) { REQUIRE(beacon::sample_initial_belief(mission, n, 7, root) == Status::ok); }
};

// Bitwise-equal doubles (without tripping -Wfloat-equal).
using test::same;

using test::sparse_params;

}  // namespace

TEST_CASE("adaptive at tau_Z equals full sparse sampling exactly (beacon)" *
          SEXTANT_SKIP_ON_MCU("builds the DefaultProfile adaptive planner (16.0 MB, sizeof on x86-64) on the heap; "
                              "the MCU profile's planners are exercised by firmware_test_mission and the image")) {
  Fixture f(12);
  for (int depth = 1; depth <= 3; ++depth) {
    for (bool leaf_expectation : {false, true}) {
      SparseParams p = sparse_params(depth, 6, 12, 1000 + static_cast<std::uint64_t>(depth));
      p.leaf_expectation = leaf_expectation;
      p.initial_original_fraction = 1.0;
      test::AllocationGuard guard;
      const Full::Result full = f.full->plan(f.model, f.root, p);
      const Adaptive::Result adaptive = f.adaptive->plan(f.model, f.root, p);
      CHECK(guard.allocations() == 0);
      REQUIRE(full.status == Status::ok);
      CHECK(adaptive.iterations == 0);
      CHECK(adaptive.original_nodes == full.total_nodes);
      for (int a = 0; a < full.num_actions; ++a) {
        CAPTURE(depth);
        CAPTURE(a);
        // Exact equality is the point: the same draws in the same order.
        CHECK(same(adaptive.ub[a], full.q[a]));
        CHECK(same(adaptive.lb[a], full.q[a]));
      }
      CHECK(adaptive.action == full.action);
    }
  }
}

TEST_CASE("adaptive at tau_Z equals full with stored depths 1..3" *
          SEXTANT_SKIP_ON_MCU("builds the DefaultProfile adaptive planner (16.0 MB, sizeof on x86-64) on the heap")) {
  Fixture f(10);
  SparseParams p = sparse_params(3, 5, 10, 77);
  p.initial_original_fraction = 1.0;
  const Full::Result full = f.full->plan(f.model, f.root, p);
  for (int stored = 1; stored <= 3; ++stored) {
    p.stored_depth = stored;
    const Adaptive::Result adaptive = f.adaptive->plan(f.model, f.root, p);
    for (int a = 0; a < full.num_actions; ++a) {
      CHECK(same(adaptive.ub[a], full.q[a]));
      CHECK(same(adaptive.lb[a], full.q[a]));
    }
  }
}

TEST_CASE("the same seed gives the same result; another seed another one" *
          SEXTANT_SKIP_ON_MCU("builds the DefaultProfile adaptive planner (16.0 MB, sizeof on x86-64) on the heap")) {
  Fixture f(20);
  SparseParams p = sparse_params(2, 8, 20, 31);
  const Adaptive::Result a1 = f.adaptive->plan(f.model, f.root, p);
  const Adaptive::Result a2 = f.adaptive->plan(f.model, f.root, p);
  p.seed = 32;
  const Adaptive::Result a3 = f.adaptive->plan(f.model, f.root, p);
  bool any_difference = false;
  for (int a = 0; a < a1.num_actions; ++a) {
    CHECK_FALSE(a1.ub[a] < a2.ub[a]);
    CHECK_FALSE(a1.ub[a] > a2.ub[a]);
    CHECK_FALSE(a1.lb[a] < a2.lb[a]);
    CHECK_FALSE(a1.lb[a] > a2.lb[a]);
    if (a1.ub[a] < a3.ub[a] || a1.ub[a] > a3.ub[a]) any_difference = true;
  }
  CHECK(a1.iterations == a2.iterations);
  CHECK(any_difference);
}
