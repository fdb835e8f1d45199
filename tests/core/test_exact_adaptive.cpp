// The adaptive exact planner against brute force (the full planner) on
// hundreds of seeded random problems: the bounds are guarantees at every
// iteration, they tighten monotonically, they meet at tau_Z, and a certified
// action is the optimal one.
#include <doctest/doctest.h>

#include <cmath>

#include "alloc_guard.hpp"
#include "sextant/pomdp/exact_adaptive.hpp"
#include "sextant/pomdp/exact_profiles.hpp"
#include "test_models.hpp"

using namespace sextant;
using exact::AdaptiveOptions;
using exact::LbRule;
using exact::Outcome;
using exact::Strategy;

namespace {

using Planner = exact::AdaptiveExactPlanner<exact::TestProfile>;
Planner g_planner;
TabularPomdpArrays<8, 4, 6> g_model;
double g_workspace[exact::full_workspace_doubles(8, 8)];

constexpr double kRelTol = 1e-9;
double tolerance(double scale) { return kRelTol * (1.0 + std::fabs(scale)); }

// Records the root bounds of every iteration and checks them as they come.
class BoundChecker final : public exact::IterationObserver {
 public:
  explicit BoundChecker(const double* q_star) : q_(q_star) {}
  void on_iteration(const exact::IterationReport& r) override {
    ++iterations_;
    for (std::size_t a = 0; a < r.ub.size(); ++a) {
      const double q = q_[a];
      if (r.lb[a] > q + tolerance(q) || r.ub[a] < q - tolerance(q)) ++violations_;
      if (have_previous_) {
        if (r.ub[a] > previous_ub_[a] + tolerance(q)) ++non_monotone_;
        if (r.lb[a] < previous_lb_[a] - tolerance(q)) ++non_monotone_;
      }
      previous_ub_[a] = r.ub[a];
      previous_lb_[a] = r.lb[a];
    }
    have_previous_ = true;
  }
  int violations_ = 0;
  int non_monotone_ = 0;
  int iterations_ = 0;

 private:
  const double* q_;
  double previous_ub_[8] = {};
  double previous_lb_[8] = {};
  bool have_previous_ = false;
};

// Any topology at all, originals below simplified nodes included.
class RandomTopology final : public exact::TopologyInit {
 public:
  RandomTopology(double p, std::uint64_t seed) : p_(p), seed_(seed) {}
  bool original(const exact::PropagatedSite& site) const override {
    return RandomStream(seed_, site.key, Purpose::topology).uniform(1) < p_;
  }
  bool originals_below_simplified() const override { return true; }

 private:
  double p_;
  std::uint64_t seed_;
};

// Every propagated node original except the root's.
class AllButRootOriginal final : public exact::TopologyInit {
 public:
  bool original(const exact::PropagatedSite& site) const override { return site.depth > 0; }
  bool originals_below_simplified() const override { return true; }
};

int argmax(const double* q, int n) {
  int best = 0;
  for (int a = 1; a < n; ++a) {
    if (q[a] > q[best]) best = a;
  }
  return best;
}

struct ProblemShape {
  int S, A, Z, L;
};

ProblemShape shape_for(int seed) {
  // Assorted sizes; deeper trees only for the smaller problems.
  const RandomStream r(static_cast<std::uint64_t>(seed), 0x5a9e, Purpose::problem);
  ProblemShape s{2 + static_cast<int>(r.below(0, 4)), 2 + static_cast<int>(r.below(1, 2)),
                 2 + static_cast<int>(r.below(2, 3)), 1 + static_cast<int>(r.below(3, 3))};
  if (s.S * s.A * s.Z <= 16 && r.below(4, 2) == 0) s.L = 4;
  return s;
}

}  // namespace

TEST_CASE("the counterexample: the paper's rule exceeds Q*, the certified rule does not") {
  test::make_paper_rule_counterexample(g_model);
  const TabularPomdp m = g_model.view();
  REQUIRE(validate(m) == Status::ok);
  double q[2] = {};
  REQUIRE(exact::solve_full(m, 4, q, g_workspace) == Status::ok);
  CHECK(q[0] == doctest::Approx(0.0));
  CHECK(q[1] == doctest::Approx(0.0));

  AdaptiveOptions options;
  options.depth = 4;
  options.max_iterations = 0;  // evaluate the given topology only
  options.stored_depth = 4;
  const AllButRootOriginal topology;
  for (const LbRule rule : {LbRule::paper, LbRule::certified}) {
    options.lb_rule = rule;
    test::AllocationGuard guard;
    g_planner.plan_from(m, options, topology, NoDeadline{}, nullptr);
    CHECK(guard.allocations() == 0);
    for (int a = 0; a < 2; ++a) {
      CHECK(g_planner.root_ub()[static_cast<std::size_t>(a)] == doctest::Approx(20.0));
      const double lb = g_planner.root_lb()[static_cast<std::size_t>(a)];
      if (rule == LbRule::paper) {
        CHECK(lb == doctest::Approx(20.0));  // > Q* = 0: not a lower bound
      } else {
        CHECK(lb == doctest::Approx(-20.0));
      }
    }
  }
}

TEST_CASE("Tiger: the adaptive planner certifies listening and converges to Q*") {
  test::make_tiger(g_model);
  const TabularPomdp m = g_model.view();
  for (int depth = 1; depth <= 5; ++depth) {
    double q[3] = {};
    REQUIRE(exact::solve_full(m, depth, q, g_workspace) == Status::ok);
    for (const Strategy strategy : {Strategy::gap, Strategy::random}) {
      AdaptiveOptions options;
      options.depth = depth;
      options.strategy = strategy;
      options.initial_original_fraction = strategy == Strategy::random ? 0.15 : 0.0;
      BoundChecker checker(q);
      test::AllocationGuard guard;
      const exact::AdaptiveResult r = g_planner.plan(m, options, NoDeadline{}, &checker);
      CHECK(guard.allocations() == 0);
      CAPTURE(depth);
      CHECK(checker.violations_ == 0);
      CHECK(checker.non_monotone_ == 0);
      // Listening and the two doors: at depth 1 opening blind is clearly worse.
      CHECK(r.certified);
      CHECK(r.outcome == Outcome::separated);
      CHECK(r.action == argmax(q, 3));
      CHECK(r.regret_bound < 0.0);
    }
  }
}

TEST_CASE("property: bounds hold, tighten and meet Q* at tau_Z on 500 random problems") {
  // Variants 0-2: the certified rule from tau_O, 15% and 50% original; variant 3: the blind rule.
  int certified_count = 0, problems = 0, ties = 0;
  for (int seed = 1; seed <= 500; ++seed) {
    const ProblemShape shape = shape_for(seed);
    const double sparsity = seed % 3 == 0 ? 0.4 : 0.0;
    test::make_random(g_model, shape.S, shape.A, shape.Z, static_cast<std::uint64_t>(seed), seed % 4 == 0 ? 1.0 : 0.95,
                      sparsity);
    const TabularPomdp m = g_model.view();
    REQUIRE(validate(m, 1e-9) == Status::ok);
    double q[4] = {};
    REQUIRE(exact::solve_full(m, shape.L, q, g_workspace) == Status::ok);
    const int best = argmax(q, shape.A);
    ++problems;
    CAPTURE(seed);
    CAPTURE(shape.S);
    CAPTURE(shape.A);
    CAPTURE(shape.Z);
    CAPTURE(shape.L);

    // 1. Refinement from several starts, with both strategies: stop at certification.
    for (int variant = 0; variant < 4; ++variant) {
      AdaptiveOptions options;
      options.depth = shape.L;
      options.lb_rule = variant == 3 ? LbRule::blind : LbRule::certified;
      options.strategy = variant == 1 ? Strategy::random : Strategy::gap;
      options.initial_original_fraction = variant == 0 ? 0.0 : (variant == 1 ? 0.15 : 0.5);
      options.switch_per_iteration = 1 + seed % 5;
      options.seed = static_cast<std::uint64_t>(seed);
      options.stored_depth = seed % 2 == 0 ? -1 : shape.L;
      BoundChecker checker(q);
      test::AllocationGuard guard;
      const exact::AdaptiveResult r = g_planner.plan(m, options, NoDeadline{}, &checker);
      REQUIRE(guard.allocations() == 0);
      CAPTURE(variant);
      CHECK(checker.violations_ == 0);
      CHECK(checker.non_monotone_ == 0);
      CHECK((r.outcome == Outcome::separated || r.outcome == Outcome::tie));
      if (r.certified) {
        CHECK(r.action == best);
        if (variant == 0) ++certified_count;
      } else {
        ++ties;
      }
    }

    // 2. All the way to tau_Z: both bounds equal Q*.
    {
      AdaptiveOptions options;
      options.depth = shape.L;
      options.strategy = seed % 2 == 0 ? Strategy::random : Strategy::gap;
      options.stop_when_certified = false;
      options.switch_per_iteration = 3;
      options.lb_rule = seed % 3 == 0 ? LbRule::blind : LbRule::certified;
      options.seed = static_cast<std::uint64_t>(seed);
      BoundChecker checker(q);
      g_planner.plan(m, options, NoDeadline{}, &checker);
      CHECK(checker.violations_ == 0);
      CHECK(checker.non_monotone_ == 0);
      for (int a = 0; a < shape.A; ++a) {
        const auto i = static_cast<std::size_t>(a);
        CHECK(std::fabs(g_planner.root_ub()[i] - q[a]) <= tolerance(q[a]));
        CHECK(std::fabs(g_planner.root_lb()[i] - q[a]) <= tolerance(q[a]));
      }
    }

    // 3. Arbitrary topologies (originals below simplified nodes too): the
    // certified rule is a valid bound for every one of them, and refining
    // them keeps it valid and monotone.
    {
      AdaptiveOptions options;
      options.depth = shape.L;
      options.stored_depth = shape.L;
      options.max_iterations = 20;
      options.switch_per_iteration = 2;
      options.lb_rule = seed % 2 == 0 ? LbRule::blind : LbRule::certified;
      options.seed = static_cast<std::uint64_t>(seed);
      const RandomTopology topology(0.2 + 0.6 * (seed % 5) / 4.0, static_cast<std::uint64_t>(seed));
      BoundChecker checker(q);
      g_planner.plan_from(m, options, topology, NoDeadline{}, &checker);
      CHECK(checker.violations_ == 0);
      CHECK(checker.non_monotone_ == 0);
    }
  }
  MESSAGE("problems: " << problems << ", certified from tau_O: " << certified_count
                       << ", runs ending in a tie: " << ties);
  CHECK(certified_count > problems * 9 / 10);  // random Q* ties are rare
}

TEST_CASE("budgets end in reported outcomes with the best action so far") {
  test::make_random(g_model, 3, 2, 6, 7, 0.95);
  const TabularPomdp m = g_model.view();
  AdaptiveOptions options;
  options.depth = 3;
  options.max_iterations = 0;
  options.switch_per_iteration = 1;
  const exact::AdaptiveResult r = g_planner.plan(m, options, NoDeadline{}, nullptr);
  if (!r.certified) {
    CHECK(r.outcome == Outcome::iteration_budget);
    CHECK(r.regret_bound >= 0.0);
  }

  class Expired final : public Deadline {
   public:
    bool expired() const override { return true; }
  };
  options.max_iterations = 1000;
  const exact::AdaptiveResult d = g_planner.plan(m, options, Expired{}, nullptr);
  CHECK((d.outcome == Outcome::deadline || d.outcome == Outcome::separated));
  CHECK(d.iterations == 0);

  options.depth = 99;  // beyond the compiled maximum depth
  CHECK(g_planner.plan(m, options, NoDeadline{}, nullptr).outcome == Outcome::invalid);
}

TEST_CASE("a full pool is an outcome, not a crash") {
  // TestProfile holds 8192 posterior nodes; tau_Z of this tree needs far more.
  test::make_random(g_model, 4, 3, 6, 3, 0.95);
  const TabularPomdp m = g_model.view();
  AdaptiveOptions options;
  options.depth = 5;
  options.stored_depth = 5;
  options.stop_when_certified = false;
  options.switch_per_iteration = 50;
  double q[3] = {};
  REQUIRE(exact::solve_full(m, 5, q, g_workspace) == Status::ok);
  BoundChecker checker(q);
  test::AllocationGuard guard;
  const exact::AdaptiveResult r = g_planner.plan(m, options, NoDeadline{}, &checker);
  CHECK(guard.allocations() == 0);
  CHECK(r.outcome == Outcome::pool_exhausted);
  CHECK(r.capacity_limited);
  CHECK(checker.violations_ == 0);
  CHECK(r.stored_posterior_nodes <= exact::TestProfile::kMaxPosteriorNodes);
}

TEST_CASE("the same seed gives the same bounds") {
  test::make_random(g_model, 4, 2, 5, 21, 0.95);
  const TabularPomdp m = g_model.view();
  AdaptiveOptions options;
  options.depth = 3;
  options.strategy = Strategy::random;
  options.initial_original_fraction = 0.15;
  options.seed = 5;
  options.max_iterations = 3;
  g_planner.plan(m, options, NoDeadline{}, nullptr);
  double ub[2], lb[2];
  for (int a = 0; a < 2; ++a) {
    ub[a] = g_planner.root_ub()[static_cast<std::size_t>(a)];
    lb[a] = g_planner.root_lb()[static_cast<std::size_t>(a)];
  }
  g_planner.plan(m, options, NoDeadline{}, nullptr);
  for (int a = 0; a < 2; ++a) {
    CHECK(ub[a] == g_planner.root_ub()[static_cast<std::size_t>(a)]);
    CHECK(lb[a] == g_planner.root_lb()[static_cast<std::size_t>(a)]);
  }
}

TEST_CASE("the blind lower bound is at least the certified one, and still below Q*") {
  for (int seed = 1; seed <= 50; ++seed) {
    test::make_random(g_model, 3, 2, 6, static_cast<std::uint64_t>(seed), 0.95);
    const TabularPomdp m = g_model.view();
    double q[2] = {};
    REQUIRE(exact::solve_full(m, 3, q, g_workspace) == Status::ok);
    AdaptiveOptions options;
    options.depth = 3;
    options.max_iterations = 0;  // compare the two rules on the same topology (tau_O)
    double certified_lb[2];
    g_planner.plan(m, options, NoDeadline{}, nullptr);
    for (int a = 0; a < 2; ++a) certified_lb[a] = g_planner.root_lb()[static_cast<std::size_t>(a)];
    options.lb_rule = LbRule::blind;
    g_planner.plan(m, options, NoDeadline{}, nullptr);
    for (int a = 0; a < 2; ++a) {
      const double lb = g_planner.root_lb()[static_cast<std::size_t>(a)];
      CHECK(lb >= certified_lb[a]);
      CHECK(lb <= q[a] + tolerance(q[a]));
    }
  }
}
