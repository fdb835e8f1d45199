// Laser Tag (apps/laser_tag, docs/laser-tag.md): the map and the beams'
// walls; the reading table against libm's erfc and its sampling frequencies;
// the opponent's five moves and the robot's; the rewards and the absorbing
// end; the known-opponent value's consistency (so it is at least V* for a
// known state); the conformance kit; and, on the host, the tree planners:
// adaptive at tau_Z equals full, and the focused planner's bounds bracket
// the full planner's values.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "sextant/base/portable_math.hpp"
#include "sextant/base/random.hpp"
#include "sextant/laser_tag/laser_tag_model.hpp"
#include "sextant/laser_tag/laser_tag_profile.hpp"
#include "sextant/model/conformance.hpp"
#ifndef SEXTANT_TEST_ON_MCU
#include "adaptive_matches_full.hpp"
#include "focused_matches_full.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sparse_params.hpp"
#endif

using namespace sextant;
using namespace sextant::laser_tag;

namespace {

State at(int rx, int ry, int ox, int oy, int done = 0) {
  State x;
  x.rx = static_cast<std::uint8_t>(rx);
  x.ry = static_cast<std::uint8_t>(ry);
  x.ox = static_cast<std::uint8_t>(ox);
  x.oy = static_cast<std::uint8_t>(oy);
  x.done = static_cast<std::uint8_t>(done);
  return x;
}

// Cells until the beam meets a wall, an obstacle or the opponent, walked cell by cell.
int walked_beam(const State& x, int k) {
  for (int d = 1;; ++d) {
    const int cx = x.rx + d * kBeamDx[static_cast<std::size_t>(k)];
    const int cy = x.ry + d * kBeamDy[static_cast<std::size_t>(k)];
    if (!LaserTagModel::free(cx, cy) || (cx == x.ox && cy == x.oy)) return d;
  }
}

// Every pair of free cells, a spread of them: robot cell i, opponent cell 7 i + 3.
std::vector<State> spread_states() {
  std::vector<State> states;
  for (int i = 0; i < kFreeCells; ++i) {
    const Cell r = LaserTagModel::free_cell(i);
    const Cell o = LaserTagModel::free_cell((7 * i + 3) % kFreeCells);
    states.push_back(at(r.x, r.y, o.x, o.y));
  }
  return states;
}

}  // namespace

TEST_CASE("the map: 69 free cells, each listed once; the beams' walls and the opponent stop them") {
  const LaserTagModel m;
  CHECK(m.num_actions() == 5);
  CHECK(m.discount() == 0.95);
  int free = 0;
  for (int y = 0; y < kRows; ++y) {
    for (int x = 0; x < kColumns; ++x) free += LaserTagModel::free(x, y) ? 1 : 0;
  }
  CHECK(free == kFreeCells);
  for (int i = 0; i < kFreeCells; ++i) {
    const Cell c = LaserTagModel::free_cell(i);
    CHECK(LaserTagModel::free(c.x, c.y));
    for (int j = 0; j < i; ++j) {
      const Cell d = LaserTagModel::free_cell(j);
      CHECK_FALSE((c.x == d.x && c.y == d.y));
    }
  }
  // Every robot cell, every opponent cell, every beam: the table and the
  // opponent's test against a walk.
  for (int i = 0; i < kFreeCells; ++i) {
    for (int j = 0; j < kFreeCells; ++j) {
      const Cell r = LaserTagModel::free_cell(i), o = LaserTagModel::free_cell(j);
      const State x = at(r.x, r.y, o.x, o.y);
      for (int k = 0; k < kBeams; ++k) REQUIRE(LaserTagModel::beam_cells(x, k) == walked_beam(x, k));
    }
  }
}

TEST_CASE("the reading table: each beam's buckets sum to 1 and match libm's erfc") {
  const ReadingTable t = make_reading_table();
  const auto phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  for (int z10 = -130; z10 <= 0; ++z10) {
    const double z = 0.1 * z10;
    CHECK(portable::normal_cdf_nonpositive(z) == doctest::Approx(phi(z)).epsilon(1e-12));
  }
  for (int diagonal = 0; diagonal < 2; ++diagonal) {
    for (int d = 1; d <= kMaxBeamCells; ++d) {
      const double range = diagonal != 0 ? d * std::sqrt(2.0) : static_cast<double>(d);
      const int buckets = t.buckets[static_cast<std::size_t>(diagonal)][static_cast<std::size_t>(d)];
      CHECK(buckets == std::min(static_cast<int>(std::ceil(range)), kMaxReadings));
      double sum = 0.0;
      for (int r = 0; r < buckets; ++r) {
        const double p = std::exp(
            t.log_p[static_cast<std::size_t>(diagonal)][static_cast<std::size_t>(d)][static_cast<std::size_t>(r)]);
        const double hi = std::min(r + 1 - range, 0.0) / kLaserSigma;
        const double want = 2.0 * (phi(hi) - (r == 0 ? 0.0 : phi((r - range) / kLaserSigma)));
        CAPTURE(diagonal);
        CAPTURE(d);
        CAPTURE(r);
        CHECK(p == doctest::Approx(want).epsilon(1e-10));
        sum += p;
      }
      // The diagonal beams longer than the table's readings lose their top bucket's mass.
      if (range <= kMaxReadings) CHECK(sum == doctest::Approx(1.0).epsilon(1e-12));
    }
  }
}

TEST_CASE("sampled readings follow the table, and the likelihood of every sample is finite") {
  const LaserTagModel m;
  const State x = at(0, 0, 6, 0);  // east beam stopped by the opponent at 6
  const RandomStream stream(5, 0x11u, Purpose::observation);
  constexpr int kDraws = 20000;
  std::vector<int> east(kMaxReadings, 0);
  for (int i = 0; i < kDraws; ++i) {
    const Observation z = m.sample_observation(x, kNorth, stream, static_cast<std::uint32_t>(i));
    REQUIRE(std::isfinite(m.log_observation(z, x, kNorth)));
    ++east[z.reading[kEast]];
  }
  CHECK(LaserTagModel::beam_cells(x, kEast) == 6);
  const ReadingTable& t = m.reading_table();
  for (int r = 0; r < 6; ++r) {
    CAPTURE(r);
    CHECK(static_cast<double>(east[static_cast<std::size_t>(r)]) / kDraws ==
          doctest::Approx(std::exp(t.log_p[0][6][static_cast<std::size_t>(r)])).epsilon(0.01));
  }
  CHECK(east[6] == 0);
  // A reading at or past the range is impossible; so is the same-cell
  // reading away from the opponent, and any other reading on its cell.
  Observation far = m.sample_observation(x, kNorth, stream, 0);
  far.reading[kEast] = 6;
  CHECK(m.log_observation(far, x, kNorth) == -INFINITY);
  Observation same;
  same.reading.fill(kSameCell);
  CHECK(m.log_observation(same, x, kNorth) == -INFINITY);
  const State together = at(3, 3, 3, 3);
  CHECK(m.log_observation(same, together, kNorth) == 0.0);
  CHECK(m.log_observation(m.sample_observation(x, kNorth, stream, 1), together, kNorth) == -INFINITY);
}

TEST_CASE("the opponent runs away: 0.4 in x, 0.4 in y, 0.2 stays; walls and obstacles stop it") {
  const LaserTagModel m;
  // Robot south-west of the opponent: away is east and north.
  const State x = at(0, 0, 3, 2);
  CHECK(m.apply(x, kTag, 0).ox == 4);
  CHECK(m.apply(x, kTag, 1).ox == 4);
  CHECK(m.apply(x, kTag, 2).oy == 3);
  CHECK(m.apply(x, kTag, 3).oy == 3);
  const State stay = m.apply(x, kTag, 4);
  CHECK((stay.ox == 3 && stay.oy == 2 && stay.rx == 0 && stay.ry == 0));
  // In the same column it steps east or west, 0.2 each.
  const State col = at(6, 0, 6, 3);
  CHECK(m.apply(col, kTag, 0).ox == 7);
  CHECK(m.apply(col, kTag, 1).ox == 5);
  CHECK(m.apply(col, kTag, 2).oy == 4);
  // An obstacle stops it: (5, 2) is one, east of (4, 2).
  const State blocked = at(0, 2, 4, 2);
  REQUIRE_FALSE(LaserTagModel::free(5, 2));
  CHECK(m.apply(blocked, kTag, 0).ox == 4);
  // The robot's moves; into an obstacle or off the grid it stays.
  CHECK(m.apply(at(0, 0, 9, 6), kNorth, 4).ry == 1);
  CHECK(m.apply(at(0, 0, 9, 6), kSouth, 4).ry == 0);
  CHECK(m.apply(at(0, 0, 9, 6), kWest, 4).rx == 0);
  CHECK(m.apply(at(1, 1, 9, 6), kEast, 4).rx == 1);  // (2, 1) is an obstacle
  // Five noise values, equally likely.
  const RandomStream stream(3, 0x22u, Purpose::transition);
  std::vector<int> count(5, 0);
  for (int i = 0; i < 10000; ++i)
    ++count[static_cast<std::size_t>(m.draw_noise(stream, static_cast<std::uint32_t>(i)))];
  for (const int c : count) CHECK(static_cast<double>(c) / 10000.0 == doctest::Approx(0.2).epsilon(0.02));
}

TEST_CASE("rewards: a move -1, a tag +10 on the opponent's cell (then the end) and -10 elsewhere") {
  const LaserTagModel m;
  const State together = at(4, 4, 4, 4);
  CHECK(m.reward(together, kTag) == 10.0);
  CHECK(m.reward(together, kNorth) == -1.0);
  CHECK(m.reward(at(4, 4, 6, 4), kTag) == -10.0);
  const State end = m.apply(together, kTag, 2);
  CHECK(LaserTagModel::terminal(end));
  for (int a = 0; a < kActions; ++a) {
    CHECK(m.reward(end, a) == 0.0);
    const State again = m.apply(end, a, a);
    CHECK((again.done == 1 && again.rx == end.rx && again.ox == end.ox && again.oy == end.oy));
  }
}

TEST_CASE("the known-opponent value is consistent, so at least V* for a known state") {
  const LaserTagWithKnownValue m;
  // U(x) >= R(x, a) + gamma U(x') for every action and every move of the
  // opponent: by induction no policy earns more than U from a known state.
  for (int i = 0; i < kFreeCells; ++i) {
    for (int j = 0; j < kFreeCells; ++j) {
      const Cell r = LaserTagModel::free_cell(i), o = LaserTagModel::free_cell(j);
      const State x = at(r.x, r.y, o.x, o.y);
      for (int a = 0; a < kActions; ++a) {
        for (int k = 0; k < 5; ++k) {
          const double backed = m.reward(x, a) + m.discount() * m.known_value(m.apply(x, a, k));
          REQUIRE(m.known_value(x) >= backed - 1e-12);
        }
      }
      const model::ValueRange range = m.terminal_value_range();
      REQUIRE(range.lo <= m.terminal_value(x));
      REQUIRE(m.terminal_value(x) <= range.hi);
      // The leaf's best action for the known state plus gamma h is U itself.
      const double leaf = (LaserTagModel::same_cell(x) ? 10.0 : -1.0) + m.discount() * m.terminal_value(x);
      REQUIRE(leaf == doctest::Approx(m.known_value(x)).epsilon(1e-12));
    }
  }
  CHECK(m.known_value(at(2, 2, 2, 2)) == 10.0);
  CHECK(m.known_value(at(2, 2, 3, 2)) == doctest::Approx(-1.0 + 0.95 * 10.0));
}

TEST_CASE("Laser Tag passes the conformance kit, with and without the known-opponent value") {
  std::vector<State> states = spread_states();
  states.push_back(at(3, 3, 3, 3));
  states.push_back(at(3, 3, 3, 3, 1));
  const model::ConformanceReport r = model::check_conformance(LaserTagModel{}, std::span<const State>(states));
  INFO(r.message);
  CHECK(r.ok());
  const model::ConformanceReport t = model::check_conformance(LaserTagWithKnownValue{}, std::span<const State>(states));
  INFO(t.message);
  CHECK(t.ok());
}

#ifndef SEXTANT_TEST_ON_MCU
namespace {

// The robot at (0, 3), the opponent's cell uniform over the free cells.
sparse::ParticleBelief<State, LaserTagProfile::kMaxParticles> uniform_opponent(int n) {
  sparse::ParticleBelief<State, LaserTagProfile::kMaxParticles> b;
  (void)b.assign_drawn(static_cast<std::size_t>(n), [](std::size_t i) {
    const Cell o = LaserTagModel::free_cell(static_cast<int>(i % kFreeCells));
    return at(0, 3, o.x, o.y);
  });
  return b;
}

}  // namespace

TEST_CASE("Laser Tag: adaptive at tau_Z equals full, and refinement from tau_O ends there") {
  const LaserTagWithKnownValue m;
  const auto root = uniform_opponent(kFreeCells);
  for (const std::uint64_t seed : {1u, 4u}) {
    CAPTURE(seed);
    (void)test::check_adaptive_matches_full<LaserTagWithKnownValue, LaserTagProfile>(
        m, root, test::sparse_params(2, 3, kFreeCells, seed, false), test::Refine::yes, 8);
  }
}

TEST_CASE("Laser Tag: focused bounds bracket the full planner's Q, and a certified action is its") {
  const LaserTagWithKnownValue m;
  const auto root = uniform_opponent(kFreeCells);
  auto focused = std::make_unique<sparse::FocusedSparsePlanner<LaserTagWithKnownValue, LaserTagProfile>>();
  auto full = std::make_unique<sparse::FullSparsePlanner<LaserTagWithKnownValue, LaserTagProfile>>();
  const NoDeadline none;
  test::Tally tally;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    for (const int depth : {1, 2}) {
      const sparse::SparseParams p = test::sparse_params(depth, 3, kFreeCells, seed, false);
      test::check_against_full(*focused, *full, m, root, p, none, tally);
      const test::CountdownDeadline soon(static_cast<int>(seed % 3));
      test::check_against_full(*focused, *full, m, root, p, soon, tally);
    }
  }
  // Cut short before anything below the root is expanded, every action is
  // still bounded: the terminal value's range bounds what lies beyond.
  const sparse::SparseParams p = test::sparse_params(2, 3, kFreeCells, 7, false);
  const test::CountdownDeadline at_once(0);
  const auto r = focused->plan(m, root, p, at_once);
  REQUIRE(r.outcome == Outcome::deadline);
  for (int a = 0; a < r.num_actions; ++a) {
    CHECK(std::isfinite(r.lb[a]));
    CHECK(std::isfinite(r.ub[a]));
  }
  MESSAGE("Laser Tag: " << tally.certified << " of " << tally.sessions << " sessions certified, " << tally.deadline
                        << " cut short");
  CHECK(tally.sessions == 16);
}
#endif
