// On small discrete problems the sparse-sampling estimates approach the
// exact values (the full exact planner, sextant/pomdp/exact_full.hpp) as C
// and N grow; and the adaptive planner's bounds bracket the exact Q* in the
// limit. Fixed seeds; tolerances stated below. Also exercises the tabular
// model behind the generative interface (alias tables).
#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "alloc_guard.hpp"
#include "on_mcu.hpp"
#include "sextant/pomdp/exact_adaptive.hpp"
#include "sextant/pomdp/exact_full.hpp"
#include "sextant/pomdp/exact_profiles.hpp"
#include "sextant/pomdp/sample_b0.hpp"
#include "sextant/pomdp/tabular_generative.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_default.hpp"
#include "tabular_problem.hpp"
#include "test_models.hpp"

using namespace sextant;
using namespace sextant::sparse;

namespace {

using Storage = TabularPomdpArrays<4, 2, 3>;
using Full = FullSparsePlanner<TabularGenerative, DefaultProfile>;
using Adaptive = AdaptiveSparsePlanner<TabularGenerative, DefaultProfile>;

// A random POMDP (4 states, 2 actions, 3 observations, discount 0.9, from
// `seed`) behind the tabular generative model.
struct TabularProblem : test::TabularProblem<4, 2, 3> {
  explicit TabularProblem(std::uint64_t seed) : test::TabularProblem<4, 2, 3>(seed, 0.9) {}
};

// N particles from b0 (the root every case here plans from).
void root_from(const TabularPomdp& m, int n, ParticleBelief<int, DefaultProfile::kMaxParticles>& root) {
  sample_root_from_b0(m, n, 5, root);
}

}  // namespace

TEST_CASE("alias tables sample rows with the right frequencies") {
  const double p[5] = {0.5, 0.0, 0.2, 0.25, 0.05};
  AliasEntry out[5];
  std::uint32_t idx[5];
  double scaled[5];
  build_alias_row(p, out, idx, scaled);
  Storage s;
  test::make_random(s, 4, 2, 3, 1, 0.9);
  int counts[5] = {};
  const RandomStream stream(3, 4, Purpose::generic);
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const philox::Block b = stream.block(static_cast<std::uint32_t>(i));
    const auto column = static_cast<std::uint32_t>((static_cast<std::uint64_t>(b[0]) * 5u) >> 32);
    const bool keep = b[1] < out[column].threshold || out[column].threshold == 0xFFFFFFFFu;
    ++counts[keep ? column : out[column].alias];
  }
  for (int k = 0; k < 5; ++k)
    CHECK(counts[k] / static_cast<double>(n) == doctest::Approx(p[k]).epsilon(0.02).scale(1.0));
  CHECK(counts[1] == 0);
}

TEST_CASE("sparse-sampling estimates approach the exact Q as C = N grows (tolerance 0.1 at C = N = 100)") {
  auto full = std::make_unique<Full>();
  double mean_error_small = 0.0, mean_error_large = 0.0;
  const int seeds = 6;
  for (int seed = 1; seed <= seeds; ++seed) {
    const TabularProblem problem(static_cast<std::uint64_t>(seed));
    const TabularPomdp m = problem.storage.view();
    const TabularGenerative& model = problem.model;
    double q[2] = {};
    double ws[exact::full_workspace_doubles(4, 2)];
    REQUIRE(exact::solve_full(m, 2, q, ws) == Status::ok);
    for (int size : {8, 100}) {
      ParticleBelief<int, DefaultProfile::kMaxParticles> root;
      root_from(m, size, root);
      SparseParams p;
      p.depth = 2;
      p.obs_samples = size;
      p.particles = size;
      p.seed = static_cast<std::uint64_t>(seed) * 7;
      Full::Result r;
      {
        test::AllocationGuard guard;
        r = full->plan(model, root, p);
        CHECK(guard.allocations() == 0);
      }
      const double error = 0.5 * (std::fabs(r.q[0] - q[0]) + std::fabs(r.q[1] - q[1]));
      (size == 8 ? mean_error_small : mean_error_large) += error / seeds;
    }
  }
  MESSAGE("mean |Q_hat - Q*|: C=N=8: " << mean_error_small << ", C=N=100: " << mean_error_large);
  CHECK(mean_error_large < 0.1);
  CHECK(mean_error_large < mean_error_small);
}

TEST_CASE("adaptive on a tabular model: tau_Z equals full; refinement to tau_Z ends at the full numbers" *
          SEXTANT_SKIP_ON_MCU("builds the DefaultProfile adaptive planner (16.0 MB, sizeof on x86-64) on the heap")) {
  // An action-dependent reward: the deepest level is switchable, so letting
  // the refinement run to tau_Z (every stored node switched, stored depth =
  // depth) must land exactly on the full planner's estimates, which exercises
  // the incremental re-evaluation and the walk up.
  const TabularProblem problem(3);
  const TabularPomdp m = problem.storage.view();
  const TabularGenerative& model = problem.model;
  REQUIRE_FALSE(model.state_only_reward());
  ParticleBelief<int, DefaultProfile::kMaxParticles> root;
  root_from(m, 10, root);
  auto full = std::make_unique<Full>();
  auto adaptive = std::make_unique<Adaptive>();
  SparseParams p;
  p.depth = 2;
  p.obs_samples = 6;
  p.particles = 10;
  p.seed = 99;
  p.initial_original_fraction = 1.0;
  const Full::Result f = full->plan(model, root, p);
  const Adaptive::Result at_z = adaptive->plan(model, root, p);
  for (int a = 0; a < 2; ++a) {
    CHECK_FALSE(at_z.ub[a] < f.q[a]);
    CHECK_FALSE(at_z.ub[a] > f.q[a]);
  }
  for (Strategy strategy : {Strategy::random, Strategy::gap}) {
    p.initial_original_fraction = 0.0;
    p.initial_original_depth = 0;  // tau_O at iteration 0
    p.strategy = strategy;
    p.switch_per_iteration = 1;
    p.max_iterations = 1000;
    p.stop_at_separation = false;
    Adaptive::Result r;
    {
      test::AllocationGuard guard;
      r = adaptive->plan(model, root, p);
      CHECK(guard.allocations() == 0);
    }
    CHECK((r.outcome == Outcome::tie || r.outcome == Outcome::separated));  // ran out of switchable nodes: tau_Z
    CHECK(r.original_nodes == r.total_nodes);
    for (int a = 0; a < 2; ++a) {
      CHECK_FALSE(r.ub[a] < f.q[a]);
      CHECK_FALSE(r.ub[a] > f.q[a]);
      CHECK_FALSE(r.lb[a] < f.q[a]);
      CHECK_FALSE(r.lb[a] > f.q[a]);
    }
    // Iteration 0 is tau_O.
    const auto its = adaptive->iterations();
    REQUIRE(its.size() == static_cast<std::size_t>(r.iterations) + 1);
    CHECK(its[0].original_nodes == 0);
  }
}

TEST_CASE("initial original depth: the root level starts original; depth d is tau_Z" *
          SEXTANT_SKIP_ON_MCU("builds the DefaultProfile adaptive planner (16.0 MB, sizeof on x86-64) on the heap")) {
  const TabularProblem problem(5);
  const TabularPomdp m = problem.storage.view();
  const TabularGenerative& model = problem.model;
  ParticleBelief<int, DefaultProfile::kMaxParticles> root;
  root_from(m, 10, root);
  auto full = std::make_unique<Full>();
  auto adaptive = std::make_unique<Adaptive>();
  SparseParams p;
  p.depth = 2;
  p.obs_samples = 6;
  p.particles = 10;
  p.seed = 5;
  p.initial_original_fraction = 0.0;
  const Full::Result f = full->plan(model, root, p);
  // Depth 1: exactly the root's two propagated nodes are original at iteration 0.
  p.initial_original_depth = 1;
  p.max_iterations = 0;
  (void)adaptive->plan(model, root, p);
  REQUIRE(!adaptive->iterations().empty());
  CHECK(adaptive->iterations()[0].original_nodes == 2);
  // Depth d: every propagated node original, so the numbers are the full planner's.
  p.initial_original_depth = p.depth;
  const Adaptive::Result all = adaptive->plan(model, root, p);
  CHECK(all.original_nodes == all.total_nodes);
  for (int a = 0; a < 2; ++a) {
    CHECK_FALSE(all.ub[a] < f.q[a]);
    CHECK_FALSE(all.ub[a] > f.q[a]);
    CHECK_FALSE(all.lb[a] < f.q[a]);
    CHECK_FALSE(all.lb[a] > f.q[a]);
  }
  // A negative depth is a bad argument, reported.
  p.initial_original_depth = -1;
  CHECK(adaptive->plan(model, root, p).status == Status::invalid_argument);
}

TEST_CASE("blind lower bound: between the certified lb and ub at every iteration, tau_Z lands on the full numbers" *
          SEXTANT_SKIP_ON_MCU("builds the DefaultProfile adaptive planner (16.0 MB, sizeof on x86-64) on the heap")) {
  // Same samples for both rules (common random numbers): on every topology the
  // blind lb is the certified lb or the value of an "act, then repeat" policy
  // inside the same tree, so certified lb <= blind lb <= ub, and the ub is the
  // same. Refining to tau_Z (no simplified node left) ends on the full
  // planner's numbers, which also checks the blind walk-up after each switch.
  int raised = 0;
  for (int seed = 1; seed <= 12; ++seed) {
    const TabularProblem problem(static_cast<std::uint64_t>(seed));
    const TabularPomdp m = problem.storage.view();
    const TabularGenerative& model = problem.model;
    ParticleBelief<int, DefaultProfile::kMaxParticles> root;
    root_from(m, 10, root);
    auto full = std::make_unique<Full>();
    auto certified = std::make_unique<Adaptive>();
    auto blind = std::make_unique<Adaptive>();
    SparseParams p;
    p.depth = 2;
    p.obs_samples = 6;
    p.particles = 10;
    p.seed = static_cast<std::uint64_t>(seed) * 3;
    p.initial_original_fraction = 0.0;
    p.initial_original_depth = seed % 2;  // tau_O, or the root level original
    p.strategy = Strategy::random;        // the same topology sequence under both rules
    p.switch_per_iteration = 1;
    p.stop_at_separation = false;
    const Full::Result f = full->plan(model, root, p);
    p.lb_rule = LbRule::certified;
    (void)certified->plan(model, root, p);
    p.lb_rule = LbRule::blind;
    Adaptive::Result rb;
    {
      test::AllocationGuard guard;
      rb = blind->plan(model, root, p);
      CHECK(guard.allocations() == 0);
    }
    const auto ic = certified->iterations();
    const auto ib = blind->iterations();
    REQUIRE(ic.size() == ib.size());
    for (std::size_t i = 0; i < ib.size(); ++i) {
      CAPTURE(seed);
      CAPTURE(i);
      for (int a = 0; a < 2; ++a) {
        CHECK(ib[i].ub[a] == doctest::Approx(ic[i].ub[a]).epsilon(1e-12));
        CHECK(ib[i].lb[a] >= ic[i].lb[a] - 1e-12);
        CHECK(ib[i].lb[a] <= ib[i].ub[a] + 1e-12);
        if (ib[i].lb[a] > ic[i].lb[a] + 1e-9) ++raised;
      }
    }
    CHECK(rb.original_nodes == rb.total_nodes);
    for (int a = 0; a < 2; ++a) {
      CHECK(rb.ub[a] == doctest::Approx(f.q[a]).epsilon(1e-12));
      CHECK(rb.lb[a] == doctest::Approx(f.q[a]).epsilon(1e-12));
    }
  }
  MESSAGE("iterations x actions where blind raised the certified lb: " << raised);
  CHECK(raised > 0);  // the rule does something on these problems
}

TEST_CASE("blind lower bound: at tau_O it approaches the exact planner's blind bound as C = N grow" *
          SEXTANT_SKIP_ON_MCU("builds the DefaultProfile adaptive planner (16.0 MB, sizeof on x86-64) on the heap")) {
  // The exact planner computes the blind bound from state tables (docs/algorithm.md
  // section 3); the sparse estimate of the same topology must approach
  // it (tolerance 0.1 at C = N = 100, as for the estimates above). The problems
  // must tell the rules apart, or this would not test the blind rule at all.
  static exact::AdaptiveExactPlanner<exact::TestProfile> exact_planner;
  auto adaptive = std::make_unique<Adaptive>();
  double error_blind = 0.0, error_certified = 0.0, largest_rule_gap = 0.0;
  const int seeds = 6;
  for (int seed = 1; seed <= seeds; ++seed) {
    const TabularProblem problem(static_cast<std::uint64_t>(seed));
    const TabularPomdp m = problem.storage.view();
    const TabularGenerative& model = problem.model;
    exact::AdaptiveOptions eo;
    eo.depth = 2;
    eo.strategy = Strategy::gap;
    eo.initial_original_fraction = 0.0;  // tau_O
    eo.max_iterations = 0;
    double exact_lb[2][2] = {};  // [rule][action]
    for (int rule = 0; rule < 2; ++rule) {
      eo.lb_rule = rule == 0 ? LbRule::certified : LbRule::blind;
      (void)exact_planner.plan(m, eo, NoDeadline{}, nullptr);
      for (int a = 0; a < 2; ++a) exact_lb[rule][a] = exact_planner.root_lb()[static_cast<std::size_t>(a)];
    }
    ParticleBelief<int, DefaultProfile::kMaxParticles> root;
    root_from(m, 100, root);
    SparseParams p;
    p.depth = 2;
    p.obs_samples = 100;
    p.particles = 100;
    p.seed = static_cast<std::uint64_t>(seed) * 11;
    p.initial_original_fraction = 0.0;
    p.initial_original_depth = 0;  // tau_O
    p.max_iterations = 0;
    for (int rule = 0; rule < 2; ++rule) {
      p.lb_rule = rule == 0 ? LbRule::certified : LbRule::blind;
      const Adaptive::Result r = adaptive->plan(model, root, p);
      for (int a = 0; a < 2; ++a) {
        (rule == 0 ? error_certified : error_blind) += std::fabs(r.lb[a] - exact_lb[rule][a]) / (2.0 * seeds);
      }
    }
    for (int a = 0; a < 2; ++a) largest_rule_gap = std::max(largest_rule_gap, exact_lb[1][a] - exact_lb[0][a]);
  }
  MESSAGE("mean |lb_hat - lb| at tau_O, C = N = 100: certified " << error_certified << ", blind " << error_blind
                                                                 << "; largest exact blind - certified gap "
                                                                 << largest_rule_gap);
  CHECK(largest_rule_gap > 0.3);
  CHECK(error_certified < 0.1);
  CHECK(error_blind < 0.1);
}
