// RockSample's frontier families of tours (tour_family.hpp): the best member
// the model computes equals the best of every member, each run action by
// action on the model from every particle (the west-to-east tours on
// RockSample(7, 8); the tours in any order on a five-rock map, where every
// order can be listed); no member earns less than the floor; and the planners
// take the family as a leaf option without losing what the adaptive and the
// focused planners guarantee.
#include <doctest/doctest.h>

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <vector>

#include "sextant/base/random.hpp"
#include "sextant/rocksample/rocksample_profile.hpp"
#include "sextant/rocksample/tour_family.hpp"
#ifndef SEXTANT_TEST_ON_MCU
#include "adaptive_matches_full.hpp"
#include "focused_matches_full.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sparse_params.hpp"
#endif

using namespace sextant;
using namespace sextant::rocksample;

namespace {

using Model = RockSample78Tours;
using WestToEast = RockSample78WestToEastTours;

// A member: its rocks in visiting order.
using Tour = std::vector<int>;

// Runs `tour` from x on the model (a check first when `first_check` >= 0):
// the Manhattan way to each rock, a check there, a sample on "good" and a
// second check on "bad", then east to the exit. The discounted return.
template <typename M>
double run_member(const M& m, State x, int first_check, const Tour& tour) {
  const RandomStream stream(1, 0x70u, Purpose::observation);
  double ret = 0.0, g = 1.0;
  std::uint32_t t = 0;
  const auto act = [&](int a) {
    ret += g * m.reward(x, a);
    g *= m.discount();
    x = m.apply(x, a, 0);
    ++t;
  };
  if (first_check >= 0) act(kFirstCheck + first_check);
  for (const int rock : tour) {
    const Cell c = m.map().rocks[rock];
    while (x.x < c.x) act(kEast);
    while (x.x > c.x) act(kWest);
    while (x.y < c.y) act(kNorth);
    while (x.y > c.y) act(kSouth);
    const int check = kFirstCheck + rock;
    const int reading = m.sample_observation(m.apply(x, check, 0), check, stream, t);
    act(check);
    act(reading == kObsGood ? kSample : check);
  }
  while (!m.terminal(x)) act(kEast);
  return ret;
}

// Every member the west-to-east family holds: the empty tour, and a first
// rock followed by any of the rocks after it in the map's west-to-east order.
std::vector<Tour> every_west_to_east_tour(const WestToEast& m) {
  std::vector<Tour> tours{Tour{}};
  for (int first = 0; first < WestToEast::kRocks; ++first) {
    const int rock = m.rock_in_order(first);
    const int later = WestToEast::kRocks - 1 - first;
    for (std::uint32_t s = 0; s < (1u << later); ++s) {
      Tour t{rock};
      for (int j = 0; j < later; ++j) {
        if ((s >> j) & 1u) t.push_back(m.rock_in_order(first + 1 + j));
      }
      tours.push_back(t);
    }
  }
  return tours;
}

// Every sequence of distinct rocks, the empty one included: the members of
// the family in any order.
void extend_tours(int rocks, Tour& prefix, std::vector<Tour>& out) {
  out.push_back(prefix);
  for (int r = 0; r < rocks; ++r) {
    bool used = false;
    for (const int q : prefix) used = used || q == r;
    if (used) continue;
    prefix.push_back(r);
    extend_tours(rocks, prefix, out);
    prefix.pop_back();
  }
}
std::vector<Tour> every_ordered_tour(int rocks) {
  std::vector<Tour> tours;
  Tour prefix;
  extend_tours(rocks, prefix, tours);
  return tours;
}

struct Belief {
  std::vector<State> x;
  std::vector<double> w;
  double total = 0.0;
};

template <typename M>
Belief random_belief(const M&, std::uint8_t cx, std::uint8_t cy, std::uint64_t seed, int n) {
  const RandomStream stream(seed, 0xBE11u, Purpose::problem);
  Belief b;
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::uint32_t>(i);
    b.x.push_back(State{cx, cy, static_cast<std::uint16_t>(stream.below(2 * u, 1u << M::kRocks))});
    b.w.push_back(0.05 + stream.uniform(2 * u + 1));
    b.total += b.w.back();
  }
  return b;
}

// The family's value from its definition: the best member, each run on the
// model from every particle and averaged with the weights; a check first
// means the best member for each reading, weighted by its probability.
template <typename M>
double brute_force_value(const M& m, const Belief& b, const std::vector<Tour>& tours, double* worst) {
  double best = -1e300;
  for (const Tour& t : tours) {
    double v = 0.0;
    for (std::size_t i = 0; i < b.x.size(); ++i) {
      const double r = run_member(m, b.x[i], -1, t);
      *worst = r < *worst ? r : *worst;
      v += b.w[i] * r;
    }
    best = v / b.total > best ? v / b.total : best;
  }
  for (int rock = 0; rock < M::kRocks; ++rock) {
    const double right = m.correct(b.x[0], rock);
    double best_good = -1e300, best_bad = -1e300;
    for (const Tour& t : tours) {
      double good = 0.0, bad = 0.0;
      for (std::size_t i = 0; i < b.x.size(); ++i) {
        const double says_good = M::good(b.x[i], rock) ? right : 1.0 - right;
        const double r = run_member(m, b.x[i], rock, t);
        *worst = r < *worst ? r : *worst;
        good += b.w[i] * says_good * r;
        bad += b.w[i] * (1.0 - says_good) * r;
      }
      best_good = good > best_good ? good : best_good;
      best_bad = bad > best_bad ? bad : best_bad;
    }
    const double v = (best_good + best_bad) / b.total;
    best = v > best ? v : best;
  }
  return best;
}

struct Cell2 {
  std::uint8_t x, y;
};

// The family's value against the best of `tours`, each run on the model, on
// random beliefs at each of `cells`, and on one state of weight 1 (the
// informed leaf's value); no member earns less than the floor.
template <typename M, std::size_t N>
void check_family_against_members(const M& m, const std::vector<Tour>& tours, const Cell2 (&cells)[N], int particles) {
  std::uint64_t seed = 1;
  for (const Cell2 c : cells) {
    CAPTURE(int{c.x});
    CAPTURE(int{c.y});
    const Belief b = random_belief(m, c.x, c.y, seed++, particles);
    double worst = 1e300;
    const double expected = brute_force_value(m, b, tours, &worst);
    CHECK(m.frontier_family_value(b.x.data(), b.w.data(), b.x.size(), b.total) ==
          doctest::Approx(expected).epsilon(1e-12));
    CHECK(worst >= m.frontier_family_floor());
    double none = 1e300;
    const Belief one{{b.x[0]}, {1.0}, 1.0};
    CHECK(m.frontier_family_value(one.x.data(), one.w.data(), 1, 1.0) ==
          doctest::Approx(brute_force_value(m, one, tours, &none)).epsilon(1e-12));
  }
  // Exited: nothing left to earn.
  const State exited{kExited, 0, 0xFF};
  constexpr double kOne = 1.0;
  CHECK(m.frontier_family_value(&exited, &kOne, 1, 1.0) == 0.0);
}

// Five rocks on a 5 x 5 grid, placed so that the west-to-east order is not
// the best order from every cell (rock 3 at (0, 0) is west of rock 1 at
// (1, 4) but far from it): 326 ordered tours.
constexpr RockMap<5> kMap55{5, {0, 2}, {{{2, 0}, {1, 4}, {3, 2}, {0, 0}, {4, 4}}}};

}  // namespace

TEST_CASE("the west-to-east family's value is the best of its members, each run on the model") {
  const WestToEast m(kMap78);
  const std::vector<Tour> tours = every_west_to_east_tour(m);
  CHECK(tours.size() == (1u << WestToEast::kRocks));  // the empty tour and 2^8 - 1 others
#ifdef SEXTANT_TEST_ON_MCU
  const Cell2 cells[] = {{0, 3}, {3, 4}};
  constexpr int kParticles = 4;
#else
  const Cell2 cells[] = {{0, 3}, {3, 4}, {6, 0}, {2, 2}, {5, 6}};
  constexpr int kParticles = 12;
#endif
  check_family_against_members(m, tours, cells, kParticles);
}

TEST_CASE("the any-order family's value is the best of every ordered tour, each run on the model") {
  const RockSampleWithTours<5> m(kMap55);
  const std::vector<Tour> tours = every_ordered_tour(5);
  CHECK(tours.size() == 326u);  // 1 + 5 + 20 + 60 + 120 + 120
#ifdef SEXTANT_TEST_ON_MCU
  const Cell2 cells[] = {{0, 2}, {2, 1}};
  constexpr int kParticles = 4;
#else
  const Cell2 cells[] = {{0, 2}, {2, 1}, {4, 0}, {1, 3}, {3, 3}};
  constexpr int kParticles = 12;
#endif
  check_family_against_members(m, tours, cells, kParticles);
}

TEST_CASE("the tours in any order are worth at least the west-to-east ones, and more from some beliefs") {
  const Model any(kMap78);
  const WestToEast west(kMap78);
  int above = 0;
  std::uint64_t seed = 100;
  for (std::uint8_t x = 0; x < 7; x = static_cast<std::uint8_t>(x + 2)) {
    for (std::uint8_t y = 0; y < 7; y = static_cast<std::uint8_t>(y + 3)) {
      const Belief b = random_belief(any, x, y, seed++, 16);
      const double v_any = any.frontier_family_value(b.x.data(), b.w.data(), b.x.size(), b.total);
      const double v_west = west.frontier_family_value(b.x.data(), b.w.data(), b.x.size(), b.total);
      CAPTURE(int{x});
      CAPTURE(int{y});
      CHECK(v_any >= v_west - 1e-12);
      above += v_any > v_west + 1e-9 ? 1 : 0;
    }
  }
  CHECK(above > 0);
}

TEST_CASE("the family's bound is at least its best member's value from every state alone") {
  const Model m(kMap78);
  constexpr double kOne = 1.0;
  int strictly_above = 0;
  for (std::uint8_t x = 0; x < 7; ++x) {
    for (std::uint8_t y = 0; y < 7; ++y) {
      for (std::uint32_t rocks = 0; rocks < (1u << Model::kRocks); rocks += 23) {
        const State s{x, y, static_cast<std::uint16_t>(rocks)};
        const double value = m.frontier_family_value(&s, &kOne, 1, 1.0);
        CAPTURE(x);
        CAPTURE(y);
        CAPTURE(rocks);
        CHECK(m.frontier_family_bound(s) >= value);
        strictly_above += m.frontier_family_bound(s) > value + 1e-9 ? 1 : 0;
      }
    }
  }
  CHECK(strictly_above > 0);  // the check steps cost the members something
  const State exited{kExited, 0, 0xFF};
  CHECK(m.frontier_family_bound(exited) == 0.0);
}

TEST_CASE("the empty tour is always east; a known-good rock on the way is worth its detour") {
  const Model m(kMap78);
  const State none{0, 3, 0};
  constexpr double kOne = 1.0;
  CHECK(m.frontier_family_value(&none, &kOne, 1, 1.0) == doctest::Approx(m.east_value(none)).epsilon(1e-12));
  // Rock 4 at (2, 4) good, from (0, 4): two moves, check, sample at time 3,
  // then four moves east and the exit at time 8.
  const State one{0, 4, static_cast<std::uint16_t>(1u << 4)};
  const double g = kDiscount;
  CHECK(m.frontier_family_value(&one, &kOne, 1, 1.0) ==
        doctest::Approx(10.0 * g * g * g + 10.0 * g * g * g * g * g * g * g * g).epsilon(1e-12));
}

#ifndef SEXTANT_TEST_ON_MCU
namespace {

using Profile = RockSampleProfile;

sparse::SparseParams params(int depth, std::uint64_t seed) { return test::sparse_params(depth, 3, 24, seed); }

template <typename M>
sparse::ParticleBelief<State, Profile::kMaxParticles> exact_start(const M& m) {
  sparse::ParticleBelief<State, Profile::kMaxParticles> b;
  (void)b.assign_drawn(1u << M::kRocks, [&](std::size_t i) { return m.start(static_cast<std::uint16_t>(i)); });
  return b;
}

template <typename M>
void check_adaptive_with_tours(std::initializer_list<int> depths) {
  const M m(kMap78);
  const auto root = exact_start(m);
  for (const int depth : depths) {
    for (const std::uint64_t seed : {2u, 9u}) {
      CAPTURE(depth);
      CAPTURE(seed);
      (void)test::check_adaptive_matches_full<M, Profile>(m, root, params(depth, seed), test::Refine::yes, 8);
    }
  }
}

template <typename M>
void check_focused_with_tours(std::initializer_list<int> depths, std::uint64_t seeds) {
  const M m(kMap78);
  const auto root = exact_start(m);
  auto focused = std::make_unique<sparse::FocusedSparsePlanner<M, Profile>>();
  auto full = std::make_unique<sparse::FullSparsePlanner<M, Profile>>();
  const NoDeadline none;
  test::Tally tally;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    for (const int depth : depths) {
      test::check_against_full(*focused, *full, m, root, params(depth, seed), none, tally);
      const test::CountdownDeadline soon(static_cast<int>(seed % 3));
      test::check_against_full(*focused, *full, m, root, params(depth, seed), soon, tally);
    }
  }
  MESSAGE("RockSample with tours: " << tally.certified << " of " << tally.sessions << " sessions certified, "
                                    << tally.deadline << " cut short");
  CHECK(tally.certified >= tally.sessions / 2);
  CHECK(tally.deadline > 0);
}

}  // namespace

// The planners' properties with either family; the tours in any order cost
// 2^(K + 1) times more per leaf, so they are run at d = 1, the setting the
// suite plans with.
TEST_CASE("with the tours, adaptive at tau_Z equals full, and refinement from tau_O ends there") {
  check_adaptive_with_tours<WestToEast>({1, 2});
  check_adaptive_with_tours<Model>({1});
}

TEST_CASE("the tours raise every action's value above always-east's leaf, and a check's most") {
  const RockSample78 east(kMap78, Frontier::east);
  const Model tours(kMap78);
  const auto root = exact_start(tours);
  const sparse::SparseParams p = params(1, 4);
  auto full_east = std::make_unique<sparse::FullSparsePlanner<RockSample78, Profile>>();
  auto full_tours = std::make_unique<sparse::FullSparsePlanner<Model, Profile>>();
  const auto q0 = full_east->plan(east, root, p);
  const auto q1 = full_tours->plan(tours, root, p);
  REQUIRE(q0.status == Status::ok);
  REQUIRE(q1.status == Status::ok);
  int raised = 0;
  for (int a = 0; a < q0.num_actions; ++a) {
    CHECK(q1.q[a] >= q0.q[a]);
    raised += q1.q[a] > q0.q[a] + 1e-9 ? 1 : 0;
  }
  CHECK(raised > 0);
  // Always-east's leaf sees nothing in a check; the tours value what it reads.
  CHECK(q1.q[kFirstCheck + 1] > q0.q[kFirstCheck + 1] + 1.0);
}

TEST_CASE("with the tours, focused bounds bracket the full planner's Q, and a certified action is its") {
  check_focused_with_tours<WestToEast>({1, 2}, 6);
  check_focused_with_tours<Model>({1}, 6);
}
#endif
