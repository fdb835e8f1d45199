// The batch kernels of the deepest level (noise draws, rewards, sums, the
// likelihood terms) against their one-at-a-time definitions, bit for bit. On an x86-64 host with
// AVX-512 this compares the vector clones (base/vector_clones.hpp) with the
// scalar code of this file; on the cross targets, their only build.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "sextant/base/random.hpp"
#include "sextant/beacon/beacon_model.hpp"
#include "sextant/beacon/scenario.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/draws.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_mcu.hpp"
#include "sextant/sparse/sparse_engine.hpp"
#include "sparse_params.hpp"

using sextant::Purpose;
using sextant::RandomStream;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("the wedge shortcut decides as the exact test does") {
  namespace zig = sextant::ziggurat;
  const auto& t = zig::kTables;
  const RandomStream s(3, 5, Purpose::generic);
  int shortcut_differs = 0, near_curve = 0;
  for (std::uint32_t k = 0; k < 50000; ++k) {
    const std::size_t layer = 1 + s.below(4 * k, 255);
    const double x = t.x[layer + 1] + s.uniform(4 * k + 1) * (t.x[layer] - t.x[layer + 1]);
    const double height = t.f[layer] + s.uniform(4 * k + 2) * (t.f[layer + 1] - t.f[layer]);
    shortcut_differs += zig::wedge_accepts(layer, x, height) != (height < zig::detail::density(x));
    // Points within a few ulps of the curve: the lines must not decide these.
    const double f = zig::detail::density(x);
    for (const double h : {std::nextafter(f, 0.0), f, std::nextafter(f, 2.0), f * (1.0 - 1e-14), f * (1.0 + 1e-14)}) {
      ++near_curve;
      shortcut_differs += zig::wedge_accepts(layer, x, h) != (h < f);
    }
  }
  CHECK(near_curve == 250000);
  CHECK(shortcut_differs == 0);
}

TEST_CASE("batch normal pairs equal the one-at-a-time draws, slow paths included") {
  int outside_rectangle = 0;
  for (const std::size_t count :
       {std::size_t{0}, std::size_t{1}, std::size_t{50}, std::size_t{64}, std::size_t{65}, std::size_t{200}}) {
    for (std::uint64_t key = 0; key < 300; ++key) {
      const RandomStream stream(11 + key, 0xC0FFEE ^ (key << 20), Purpose::transition);
      std::vector<sextant::sparse::NormalPair> batch(count);
      sextant::sparse::normal_pairs(stream, count, batch.data());
      for (std::size_t i = 0; i < count; ++i) {
        const auto one = sextant::sparse::normal_pair(stream, static_cast<std::uint32_t>(i));
        REQUIRE(same_bits(batch[i].first, one.first));
        REQUIRE(same_bits(batch[i].second, one.second));
        // Count the draws that left the rectangle (the test must reach them).
        const auto block = stream.block(static_cast<std::uint32_t>(i));
        const std::uint64_t lo = (static_cast<std::uint64_t>(block[1]) << 32) | block[0];
        bool inside = false;
        (void)sextant::ziggurat::rectangle_draw(lo, inside);
        outside_rectangle += inside ? 0 : 1;
      }
    }
  }
  CHECK(outside_rectangle > 500);  // ~1.2% of 114,000 first halves
}

TEST_CASE("beacon rewards in batches equal the formula, one state at a time") {
  using sextant::beacon::Point2;
  sextant::beacon::BeaconParams p;
  REQUIRE(p.beacons.push_back({0.0, 0.0}));
  REQUIRE(p.obstacles.push_back({{2.0, 2.0}, 1.0, 50.0}));
  REQUIRE(p.obstacles.push_back({{5.0, 1.0}, 0.7, 30.0}));
  REQUIRE(p.obstacles.push_back({{1.0, 6.0}, 1.5, 80.0}));
  p.goal = {6.0, 6.0};
  for (const Point2 a : {Point2{1, 0}, Point2{0, 1}, Point2{-1, 0}, Point2{0, -1}}) REQUIRE(p.actions.push_back(a));
  REQUIRE(sextant::beacon::validate(p) == sextant::Status::ok);
  const sextant::beacon::BeaconModel model(p);
  auto formula = [&](const Point2& x) {
    const double dx = x.x - p.goal.x, dy = x.y - p.goal.y;
    double r = p.reward_scale / (std::sqrt(dx * dx + dy * dy) + p.goal_epsilon);
    for (const auto& o : p.obstacles) {
      const double ex = x.x - o.center.x, ey = x.y - o.center.y;
      r -= ex * ex + ey * ey <= o.radius * o.radius ? o.penalty : 0.0;
    }
    return r;
  };
  const RandomStream stream(21, 8, Purpose::transition);
  int penalised = 0;
  for (const std::size_t n : {std::size_t{1}, std::size_t{7}, std::size_t{50}, std::size_t{64}, std::size_t{100}}) {
    for (std::uint32_t trial = 0; trial < 200; ++trial) {
      const Point2 x{7.0 * stream.uniform(2 * trial), 7.0 * stream.uniform(2 * trial + 1)};
      const int a = static_cast<int>(trial % 4);
      std::vector<sextant::sparse::NormalPair> noise(n);
      sextant::sparse::normal_pairs(RandomStream(trial, n, Purpose::transition), n, noise.data());
      std::vector<Point2> successors(n);
      std::vector<double> batch(n), successor_batch(n);
      for (std::size_t i = 0; i < n; ++i) successors[i] = model.apply(x, a, noise[i]);
      model.rewards(successors.data(), n, batch.data());
      model.successor_rewards(x, a, noise.data(), n, successor_batch.data());
      for (std::size_t i = 0; i < n; ++i) {
        const double expected = formula(successors[i]);
        REQUIRE(same_bits(batch[i], expected));
        REQUIRE(same_bits(successor_batch[i], expected));
        REQUIRE(same_bits(model.reward(successors[i], a), expected));
        penalised += expected < 0.0 ? 1 : 0;
      }
    }
  }
  CHECK(penalised > 0);  // the obstacle terms were exercised
}

TEST_CASE("lane_sum: every element once, any length") {
  std::vector<double> v;
  for (int n = 0; n <= 40; ++n) {
    double expected = 0.0;
    for (int i = 0; i < n; ++i) expected += static_cast<double>(i + 1);  // exact in doubles
    v.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = static_cast<double>(i + 1);
    CHECK(sextant::sparse::lane_sum(v.data(), v.size()) == expected);
  }
  // The fixed order, lanes l, l + 8, ... then pairwise: here a sequential sum
  // gives 0 (1e16 absorbs each 1), the lanes 2 (the 1s meet in other lanes).
  const double big[9] = {1e16, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1e16};
  CHECK(sextant::sparse::lane_sum(big, 9) == 2.0);
}

TEST_CASE("batch Philox blocks equal the one-at-a-time blocks") {
  for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{63}, std::size_t{64}, std::size_t{130}}) {
    for (std::uint64_t key = 0; key < 50; ++key) {
      const RandomStream stream(key * 0x9E3779B97F4A7C15ull, key + 1, Purpose::transition);
      std::vector<sextant::philox::Block> batch(count);
      sextant::sparse::philox_blocks(stream, count, batch.data());
      for (std::size_t i = 0; i < count; ++i) REQUIRE(batch[i] == stream.block(static_cast<std::uint32_t>(i)));
    }
  }
}

namespace {

// The beacon model without its likelihood terms: the planners fall back to
// log_observation for every particle and observation.
struct BeaconWithoutTerms : sextant::beacon::BeaconModel {
  using BeaconModel::BeaconModel;
  LikelihoodTerms likelihood_terms(const State&, int) const = delete;
};
static_assert(sextant::model::HasLikelihoodTerms<sextant::beacon::BeaconModel>);
static_assert(!sextant::model::HasLikelihoodTerms<BeaconWithoutTerms>);

template <template <class, class> class Planner>
void check_same_plans_with_and_without_terms() {
  using sextant::sparse::McuProfile;
  const sextant::beacon::Scenario mission = sextant::beacon::default_scenario();
  const sextant::beacon::BeaconModel with(mission.model);
  const BeaconWithoutTerms without(mission.model);
  sextant::sparse::ParticleBelief<sextant::beacon::Point2, McuProfile::kMaxParticles> root;
  REQUIRE(sextant::beacon::sample_initial_belief(mission, 12, 5, root) == sextant::Status::ok);
  const auto a = std::make_unique<Planner<sextant::beacon::BeaconModel, McuProfile>>();
  const auto b = std::make_unique<Planner<BeaconWithoutTerms, McuProfile>>();
  int certified = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (const bool leaf_expectation : {false, true}) {
      const sextant::sparse::SparseParams p = sextant::test::sparse_params(3, 6, 12, seed, leaf_expectation);
      const auto x = a->plan(with, root, p);
      const auto y = b->plan(without, root, p);
      REQUIRE(x.status == y.status);
      CHECK(x.action == y.action);
      CHECK(x.iterations == y.iterations);
      certified += x.certified ? 1 : 0;
      for (int k = 0; k < x.num_actions; ++k) {
        CAPTURE(seed);
        CAPTURE(k);
        CHECK(same_bits(x.q[k], y.q[k]));
        CHECK(same_bits(x.ub[k], y.ub[k]));
        CHECK(same_bits(x.lb[k], y.lb[k]));
      }
    }
  }
  MESSAGE(certified << " of 12 sessions certified");
}

}  // namespace

TEST_CASE("the likelihood terms change no number of any planner") {
  SUBCASE("full") { check_same_plans_with_and_without_terms<sextant::sparse::FullSparsePlanner>(); }
  SUBCASE("adaptive") { check_same_plans_with_and_without_terms<sextant::sparse::AdaptiveSparsePlanner>(); }
  SUBCASE("focused") { check_same_plans_with_and_without_terms<sextant::sparse::FocusedSparsePlanner>(); }
}
