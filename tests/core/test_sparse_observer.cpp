// The adaptive sparse planner reports every iteration to its
// IterationObserver (base/iteration_observer.hpp, the interface the exact
// planner reports to as well): in order, from iteration 0 (the initial
// topology), with the root bounds and original-node counts the planner
// records (iterations()), and with the number of nodes each iteration
// switched.
#include <doctest/doctest.h>

#include <cstddef>
#include <cstdint>

#include "same_value.hpp"
#include "sextant/pomdp/sample_b0.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "tabular_problem.hpp"

using namespace sextant;
using namespace sextant::sparse;

namespace {

struct SmallProfile {
  static constexpr int kMaxDepth = 3;
  static constexpr int kMaxActions = 2;
  static constexpr int kMaxObsSamples = 4;
  static constexpr std::size_t kMaxParticles = 8;
  static constexpr int kMaxStoredDepth = 3;
  static constexpr std::size_t kMaxPoolNodes = 1 + 8 + 64;
  static constexpr int kMaxIterations = 100;
  static constexpr const char* kName = "observer";
};

using Problem = test::TabularProblem<5, 2, 4>;
using Planner = AdaptiveSparsePlanner<TabularGenerative, SmallProfile>;

Planner g_planner;  // static: off the stack of the small targets

using test::same;

// Keeps what each report said (the spans are valid only during the call).
struct Reports final : IterationObserver {
  static constexpr std::size_t kCapacity = SmallProfile::kMaxIterations + 1;
  int count = 0;
  int iteration[kCapacity] = {};
  double ub[kCapacity][2] = {};
  double lb[kCapacity][2] = {};
  std::size_t num_bounds[kCapacity] = {};
  std::uint64_t original[kCapacity] = {};
  std::size_t switched[kCapacity] = {};

  void on_iteration(const IterationReport& r) override {
    REQUIRE(count < static_cast<int>(kCapacity));
    const auto i = static_cast<std::size_t>(count++);
    iteration[i] = r.iteration;
    num_bounds[i] = r.ub.size();
    REQUIRE(r.lb.size() == r.ub.size());
    for (std::size_t a = 0; a < r.ub.size() && a < 2; ++a) {
      ub[i][a] = r.ub[a];
      lb[i][a] = r.lb[a];
    }
    original[i] = r.original_nodes;
    switched[i] = r.switched;
  }
};

}  // namespace

TEST_CASE("the adaptive sparse planner reports each iteration's recorded root bounds") {
  int refined = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    CAPTURE(seed);
    const Problem problem(seed, 0.95);
    ParticleBelief<int, SmallProfile::kMaxParticles> root;
    sample_root_from_b0(problem.storage.view(), 8, seed, root);
    SparseParams p;
    p.depth = 3;
    p.obs_samples = 4;
    p.particles = 8;
    p.seed = seed;
    p.switch_per_iteration = 2;
    p.max_iterations = SmallProfile::kMaxIterations;
    p.stop_at_separation = false;  // refine as far as the tree allows: many iterations
    const NoDeadline none;
    Reports reports;
    const Planner::Result r = g_planner.plan(problem.model, root, p, none, &reports);
    REQUIRE(r.status != Status::invalid_argument);
    const auto records = g_planner.iterations();
    REQUIRE(reports.count == r.iterations + 1);
    REQUIRE(records.size() == static_cast<std::size_t>(reports.count));
    refined += r.iterations > 0 ? 1 : 0;
    for (std::size_t i = 0; i < records.size(); ++i) {
      CAPTURE(i);
      CHECK(reports.iteration[i] == static_cast<int>(i));
      CHECK(reports.num_bounds[i] == static_cast<std::size_t>(r.num_actions));
      CHECK(reports.original[i] == records[i].original_nodes);
      if (i == 0) {
        CHECK(reports.switched[i] == 0);
      } else {
        CHECK(reports.switched[i] >= 1);
        CHECK(reports.switched[i] <= static_cast<std::size_t>(p.switch_per_iteration));
      }
      for (int a = 0; a < r.num_actions; ++a) {
        CHECK(same(reports.ub[i][a], records[i].ub[a]));
        CHECK(same(reports.lb[i][a], records[i].lb[a]));
      }
    }
  }
  CHECK(refined > 0);
}

TEST_CASE("the adaptive sparse planner runs without an observer") {
  const Problem problem(1, 0.95);
  ParticleBelief<int, SmallProfile::kMaxParticles> root;
  sample_root_from_b0(problem.storage.view(), 8, 1, root);
  SparseParams p;
  p.depth = 3;
  p.obs_samples = 4;
  p.particles = 8;
  const NoDeadline none;
  const Planner::Result with_null = g_planner.plan(problem.model, root, p, none, nullptr);
  const Planner::Result without = g_planner.plan(problem.model, root, p);
  CHECK(with_null.iterations == without.iterations);
  CHECK(with_null.action == without.action);
  for (int a = 0; a < with_null.num_actions; ++a) {
    CHECK(same(with_null.ub[a], without.ub[a]));
    CHECK(same(with_null.lb[a], without.lb[a]));
  }
}
