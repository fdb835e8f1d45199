// Sparse sampling on the hand-written Tiger model converges to the exact
// planner's Q* of the same problem as a table (test_models.hpp's make_tiger),
// and what the adaptive planner's sampled bounds guarantee on the same samples
// (docs/algorithm.md sections 3 and 6).
//
// The root is b0 itself: N particles, half in each state, so the only errors
// are those of the sampled tree. The tolerance on the mean |Q_hat - Q*| over
// the seeds is 6 / sqrt(C): the 1/sqrt(C) rate of sparse sampling, with the
// constant set by the worst case measured over 30 seeds, the open actions at
// L = 2 and C = N = 10 (mean error 1.03, standard deviation 1.58 per seed: with
// 10 particles the belief after opening is often far from uniform, and the max
// over actions turns that noise into value), which 32 seeds keep within three
// standard errors of 1.90. At larger C the measured errors fall faster than
// 1/sqrt(C), so each level must also beat the one before it.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <memory>

#include "alloc_guard.hpp"
#include "same_value.hpp"
#include "sextant/pomdp/exact_full.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/tiger/tiger_model.hpp"
#include "test_models.hpp"

using namespace sextant;
using namespace sextant::sparse;
using tiger::TigerModel;

namespace {

// Room for C = N = 160 at depth 3; nothing is stored by the full planner.
struct ConvergenceProfile {
  static constexpr int kMaxDepth = 3;
  static constexpr int kMaxActions = 3;
  static constexpr int kMaxObsSamples = 160;
  static constexpr std::size_t kMaxParticles = 160;
  static constexpr int kMaxStoredDepth = 2;
  static constexpr std::size_t kMaxPoolNodes = 1;
  static constexpr int kMaxIterations = 1;
  static constexpr const char* kName = "tiger-convergence";
};

// The adaptive planner on a depth-2 tree with C = 8: the root and its 3 * 8
// children are stored, so every propagated node can be switched (Tiger's
// reward depends on the action, so the deepest level is switchable too).
struct BracketProfile {
  static constexpr int kMaxDepth = 2;
  static constexpr int kMaxActions = 3;
  static constexpr int kMaxObsSamples = 8;
  static constexpr std::size_t kMaxParticles = 8;
  static constexpr int kMaxStoredDepth = 2;
  static constexpr std::size_t kMaxPoolNodes = 1 + 3 * 8;
  static constexpr int kMaxIterations = 200;
  static constexpr const char* kName = "tiger-bracket";
};

using Full = FullSparsePlanner<TigerModel, ConvergenceProfile>;
using SmallFull = FullSparsePlanner<TigerModel, BracketProfile>;
using Adaptive = AdaptiveSparsePlanner<TigerModel, BracketProfile>;

TabularPomdpArrays<2, 3, 2> g_table;
double g_workspace[exact::full_workspace_doubles(2, 4)];

// Q*(b0, a) of the table at depth L.
void exact_q(int depth, double q[3]) {
  test::make_tiger(g_table);
  REQUIRE(exact::solve_full(g_table.view(), depth, std::span<double>(q, 3), g_workspace) == Status::ok);
}

// b0 = (1/2, 1/2) exactly, as n (even) equally weighted particles.
template <std::size_t M>
void uniform_root(int n, ParticleBelief<int, M>& root) {
  root.set_size(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    root.state(static_cast<std::size_t>(i)) = i % 2;
    root.set_log_weight(static_cast<std::size_t>(i), 0.0);
  }
  (void)root.normalise();
}

// Bitwise-equal doubles (without tripping -Wfloat-equal).
using test::same;

struct Level {
  int c;      // C = N
  int seeds;  // fewer where each plan costs more and the estimate varies less
};

// Mean |Q_hat - Q*| per action over the seeds at each level; checks the
// tolerance 6 / sqrt(C) and that the error shrinks from level to level.
void check_convergence(int depth, const Level* levels, int count) {
  double q[3];
  exact_q(depth, q);
  auto full = std::make_unique<Full>();
  double previous[3] = {};
  for (int k = 0; k < count; ++k) {
    const Level level = levels[k];
    ParticleBelief<int, ConvergenceProfile::kMaxParticles> root;
    uniform_root(level.c, root);
    double error[3] = {}, mean[3] = {};
    for (int seed = 1; seed <= level.seeds; ++seed) {
      SparseParams p;
      p.depth = depth;
      p.obs_samples = level.c;
      p.particles = level.c;
      p.seed = static_cast<std::uint64_t>(seed);
      Full::Result r;
      {
        test::AllocationGuard guard;
        r = full->plan(TigerModel{}, root, p);
        CHECK(guard.allocations() == 0);
      }
      REQUIRE(r.status == Status::ok);
      for (int a = 0; a < 3; ++a) {
        error[a] += std::fabs(r.q[a] - q[a]) / level.seeds;
        mean[a] += r.q[a] / level.seeds;
      }
    }
    const double tolerance = 6.0 / std::sqrt(static_cast<double>(level.c));
    for (int a = 0; a < 3; ++a) {
      MESSAGE("L = " << depth << ", C = N = " << level.c << ", " << level.seeds << " seeds, action " << a
                     << ": Q* = " << q[a] << ", mean Q_hat = " << mean[a] << ", mean |error| = " << error[a]
                     << " (tolerance " << tolerance << ")");
      CAPTURE(depth);
      CAPTURE(level.c);
      CAPTURE(a);
      CHECK(error[a] <= tolerance);
      // The error shrinks with C (or is already zero: the open actions at
      // L = 2 and C = N = 160 come out exact on these seeds).
      if (k > 0) CHECK((error[a] < previous[a] || same(error[a], 0.0)));
      previous[a] = error[a];
    }
  }
}

}  // namespace

TEST_CASE("the table's exact Q* of Tiger is the published one (the reference below)") {
  double q[3];
  exact_q(2, q);
  CHECK(q[0] == doctest::Approx(2.3098).epsilon(1e-10));
  exact_q(3, q);
  CHECK(q[0] == doctest::Approx(1.79554421875).epsilon(1e-10));
}

TEST_CASE("full sparse sampling on TigerModel approaches the exact Q*, L = 2, C = N = 10, 40, 160") {
  const Level levels[] = {{10, 32}, {40, 8}, {160, 1}};
  check_convergence(2, levels, 3);
}

TEST_CASE("full sparse sampling on TigerModel approaches the exact Q*, L = 3, C = N = 10, 20") {
  const Level levels[] = {{10, 16}, {20, 4}};
  check_convergence(3, levels, 2);
}

TEST_CASE("adaptive on TigerModel: lb_hat <= ub_hat at every topology, and tau_Z lands on the full estimate") {
  // What holds on a sampled tree (docs/algorithm.md section 3): at every
  // topology the certified rule and the max rule run on the same sampled
  // tree, so lb_hat <= ub_hat; at tau_Z both equal the full planner's
  // estimate on the same samples. What does not hold: lb_hat <= Q_hat_full <=
  // ub_hat at a topology in between. A simplified child delta(x_j) and the
  // original child b_{z_j} grow different subtrees from different samples,
  // so the inequality Q* obeys can fail on one sample. On Tiger with these
  // seeds it holds at every topology (the intervals are wide; the count is
  // printed); on the random 4-state problems of
  // tests/core/test_sparse_convergence.cpp (C = 6, N = 8, depth 2) it fails at
  // about a third of the topologies. So it is counted here, not asserted.
  auto full = std::make_unique<SmallFull>();
  auto adaptive = std::make_unique<Adaptive>();
  ParticleBelief<int, BracketProfile::kMaxParticles> root;
  uniform_root(8, root);
  int topologies = 0, outside = 0;
  for (int seed = 1; seed <= 6; ++seed) {
    SparseParams p;
    p.depth = 2;
    p.obs_samples = 8;
    p.particles = 8;
    p.seed = static_cast<std::uint64_t>(seed);
    const SmallFull::Result f = full->plan(TigerModel{}, root, p);
    p.initial_original_fraction = 0.0;
    p.initial_original_depth = 0;  // tau_O at iteration 0
    p.strategy = seed % 2 == 0 ? Strategy::gap : Strategy::random;
    p.switch_per_iteration = 1;
    p.stop_at_separation = false;
    p.max_iterations = BracketProfile::kMaxIterations;
    Adaptive::Result r;
    {
      test::AllocationGuard guard;
      r = adaptive->plan(TigerModel{}, root, p);
      CHECK(guard.allocations() == 0);
    }
    CAPTURE(seed);
    REQUIRE(r.status == Status::ok);
    CHECK(r.original_nodes == r.total_nodes);  // refined all the way to tau_Z
    const auto its = adaptive->iterations();
    for (std::size_t i = 0; i < its.size(); ++i) {
      CAPTURE(i);
      ++topologies;
      bool inside = true;
      for (int a = 0; a < 3; ++a) {
        CHECK(its[i].lb[a] <= its[i].ub[a]);
        inside = inside && its[i].lb[a] <= f.q[a] && f.q[a] <= its[i].ub[a];
      }
      if (!inside) ++outside;
    }
    for (int a = 0; a < 3; ++a) {
      CHECK(same(r.ub[a], f.q[a]));
      CHECK(same(r.lb[a], f.q[a]));
    }
  }
  MESSAGE("topologies where [lb_hat, ub_hat] misses the full estimate for some action: " << outside << " of "
                                                                                         << topologies);
}
