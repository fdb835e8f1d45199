// gap's candidate scan keeps only the k best candidates as it goes, reads
// scores cached per (node, action), and skips the blocks of nodes whose best
// cached score cannot beat the k-th kept one. All of that must choose exactly
// the switches that listing every candidate and sorting them chooses: a
// profile with kTopKLimit = 0 makes the planner do the latter, and the two
// sessions must agree iteration for iteration, bit for bit.
#include <doctest/doctest.h>

#include <cstdint>

#include "same_value.hpp"
#include "sextant/pomdp/sample_b0.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "tabular_problem.hpp"

using namespace sextant;
using namespace sextant::sparse;

namespace {

// d = 3, C = 8, |A| = 2 with an action-dependent reward: 1 + 16 + 256 stored
// posteriors, so the scan crosses 18 blocks of 16 nodes.
struct ScanProfile {
  static constexpr int kMaxDepth = 3;
  static constexpr int kMaxActions = 2;
  static constexpr int kMaxObsSamples = 8;
  static constexpr std::size_t kMaxParticles = 8;
  static constexpr int kMaxStoredDepth = 3;
  static constexpr std::size_t kMaxPoolNodes = 1 + 16 + 256;
  static constexpr int kMaxIterations = 300;
  static constexpr const char* kName = "scan";
};
struct SortProfile : ScanProfile {
  static constexpr std::size_t kTopKLimit = 0;
};

using Problem = test::TabularProblem<6, 2, 5>;
using Scanning = AdaptiveSparsePlanner<TabularGenerative, ScanProfile>;
using Sorting = AdaptiveSparsePlanner<TabularGenerative, SortProfile>;

Scanning g_scanning;  // static: off the stack of the small targets
Sorting g_sorting;

using test::same;

}  // namespace

TEST_CASE("gap's scan chooses the same switches as sorting every candidate") {
  int sessions = 0, refined = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Problem problem(seed, 0.95);
    ParticleBelief<int, ScanProfile::kMaxParticles> root;
    sample_root_from_b0(problem.storage.view(), 8, seed, root);
    for (const LbRule rule : {LbRule::certified, LbRule::blind}) {
      for (const int k : {1, 3, 5}) {
        CAPTURE(seed);
        CAPTURE(k);
        SparseParams p;
        p.depth = 3;
        p.obs_samples = 8;
        p.particles = 8;
        p.seed = seed;
        p.lb_rule = rule;
        p.switch_per_iteration = k;
        p.max_iterations = 300;
        const Scanning::Result scanned = g_scanning.plan(problem.model, root, p);
        const Sorting::Result sorted = g_sorting.plan(problem.model, root, p);
        ++sessions;
        refined += scanned.iterations > 0 ? 1 : 0;
        REQUIRE(scanned.iterations == sorted.iterations);
        CHECK(scanned.outcome == sorted.outcome);
        CHECK(scanned.action == sorted.action);
        const auto a = g_scanning.iterations();
        const auto b = g_sorting.iterations();
        REQUIRE(a.size() == b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
          CAPTURE(i);
          CHECK(a[i].original_nodes == b[i].original_nodes);
          for (int x = 0; x < scanned.num_actions; ++x) {
            CHECK(same(a[i].ub[x], b[i].ub[x]));
            CHECK(same(a[i].lb[x], b[i].lb[x]));
          }
        }
      }
    }
  }
  // Most sessions must refine for this to test anything.
  CHECK(refined * 2 > sessions);
}
