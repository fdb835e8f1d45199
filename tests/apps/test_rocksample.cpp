// RockSample (apps/rocksample): the standard maps, the rewards of a fixed
// action sequence, the sensor against its formula and by frequency, the
// hindsight value against a brute-force search over tours, and the
// conformance kit with the frontier bound hooks.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

#include "sextant/base/random.hpp"
#include "sextant/model/conformance.hpp"
#include "sextant/rocksample/rocksample_model.hpp"

using namespace sextant;
using namespace sextant::rocksample;

namespace {

// The models hold a table over subsets of rocks (16 KiB for (7, 8), 176 KiB
// for (11, 11)): static storage, not the stack of a small target.
const RockSample78& rs78() {
  static const RockSample78 m(kMap78);
  return m;
}
const RockSample1111& rs1111() {
  static const RockSample1111 m(kMap1111);
  return m;
}
const RockSample78& model78_east() {
  static const RockSample78 m(kMap78, Frontier::east);
  return m;
}

constexpr double kGamma = 0.95;

double gamma_pow(int k) {
  double p = 1.0;
  for (int i = 0; i < k; ++i) p *= kGamma;
  return p;
}

// The best return with the rocks known, by trying every order of every
// subset of the good rocks (exhaustive; the good rocks are few in the tests).
template <typename Model>
double brute_force(const Model& m, int x, int y, std::uint32_t good) {
  double best = 10.0 * gamma_pow(m.size() - 1 - x);
  for (int i = 0; i < Model::kRocks; ++i) {
    if (((good >> i) & 1u) == 0) continue;
    const Cell r = m.map().rocks[i];
    const int d = std::abs(x - r.x) + std::abs(y - r.y);
    const double v = gamma_pow(d) * (10.0 + kGamma * brute_force(m, r.x, r.y, good & ~(1u << i)));
    best = v > best ? v : best;
  }
  return best;
}

}  // namespace

TEST_CASE("the standard maps: sizes, starts, rocks and actions") {
  const RockSample78& m = rs78();
  CHECK(m.size() == 7);
  CHECK(m.num_actions() == 13);
  CHECK(m.discount() == 0.95);
  CHECK(m.map().start.x == 0);
  CHECK(m.map().start.y == 3);
  const int rocks78[8][2] = {{2, 0}, {0, 1}, {3, 1}, {6, 3}, {2, 4}, {3, 4}, {5, 5}, {1, 6}};
  for (int i = 0; i < 8; ++i) {
    CHECK(m.map().rocks[i].x == rocks78[i][0]);
    CHECK(m.map().rocks[i].y == rocks78[i][1]);
    CHECK(m.rock_here(State{static_cast<std::uint8_t>(rocks78[i][0]), static_cast<std::uint8_t>(rocks78[i][1]), 0}) ==
          i);
  }
  CHECK(m.rock_here(m.start(0)) == -1);
  const RockSample1111& b = rs1111();
  CHECK(b.size() == 11);
  CHECK(b.num_actions() == 16);
  CHECK(b.map().start.x == 0);
  CHECK(b.map().start.y == 5);
  CHECK(b.map().rocks[10].x == 9);
  CHECK(b.map().rocks[10].y == 9);
}

TEST_CASE("a fixed action sequence earns exactly its rewards") {
  const RockSample78& m = rs78();
  const RandomStream s(1, 7, Purpose::transition);
  // From the start (0, 3) with every rock good: west into the wall (-100),
  // east twice and south three times to rock 0 at (2, 0), sample it (+10),
  // sample it again (now bad: -10), east four times to the east column and
  // once more to exit (+10), then anything (0: the exit is absorbing).
  const int plan[] = {kWest, kEast, kEast, kSouth, kSouth, kSouth, kSample, kSample,
                      kEast, kEast, kEast, kEast,  kEast,  kNorth, kSample};
  State x = m.start(0xFF);
  double total = 0.0;
  for (int t = 0; t < static_cast<int>(sizeof(plan) / sizeof(plan[0])); ++t) {
    total += gamma_pow(t) * m.reward(x, plan[t]);
    x = m.step(x, plan[t], s, static_cast<std::uint32_t>(t));
    if (t == 0) CHECK(x.x == 0);  // the wall leaves the robot where it was
    if (t == 6) CHECK(x.rocks == 0xFE);
  }
  CHECK(m.terminal(x));
  const double expected = -100.0 + 10.0 * gamma_pow(6) - 10.0 * gamma_pow(7) + 10.0 * gamma_pow(12);
  CHECK(total == doctest::Approx(expected).epsilon(1e-14));
  // The other walls and sampling where there is no rock.
  CHECK(m.reward(State{3, 6, 0}, kNorth) == -100.0);
  CHECK(m.reward(State{3, 0, 0}, kSouth) == -100.0);
  CHECK(m.reward(State{1, 1, 0}, kSample) == -100.0);
  CHECK(m.reward(State{6, 2, 0}, kEast) == 10.0);
  CHECK(m.reward(State{6, 2, 0}, kFirstCheck) == 0.0);
}

TEST_CASE("the sensor: (1 + 2^(-d/20)) / 2, its logarithms, and its frequency") {
  const RockSample78& m = rs78();
  const State at_rock{2, 0, 0x01};
  CHECK(m.correct(at_rock, 0) == 1.0);
  CHECK(std::isinf(m.log_observation(kObsBad, at_rock, kFirstCheck + 0)));
  CHECK(m.log_observation(kObsGood, at_rock, kFirstCheck + 0) == 0.0);
  // Every cell against every rock: the portable exp and log against libm.
  for (int x = 0; x < 7; ++x) {
    for (int y = 0; y < 7; ++y) {
      for (int r = 0; r < 8; ++r) {
        const State s{static_cast<std::uint8_t>(x), static_cast<std::uint8_t>(y), 0};
        const double dx = x - m.map().rocks[r].x, dy = y - m.map().rocks[r].y;
        const double want = 0.5 * (1.0 + std::pow(2.0, -std::sqrt(dx * dx + dy * dy) / 20.0));
        CHECK(m.correct(s, r) == doctest::Approx(want).epsilon(1e-15));
        // rock r is bad in s: "bad" is the correct reading.
        CHECK(m.log_observation(kObsBad, s, kFirstCheck + r) == doctest::Approx(std::log(want)).epsilon(1e-14));
        if (want < 1.0) {
          CHECK(m.log_observation(kObsGood, s, kFirstCheck + r) ==
                doctest::Approx(std::log(1.0 - want)).epsilon(1e-12));
        }
      }
    }
  }
  // Non-check actions observe "none", with certainty.
  CHECK(m.sample_observation(m.start(0), kEast, RandomStream(1, 2, Purpose::observation), 0) == kObsNone);
  CHECK(m.log_observation(kObsNone, m.start(0), kSample) == 0.0);
  CHECK(std::isinf(m.log_observation(kObsGood, m.start(0), kSample)));
  // From the start, rock 3 at (6, 3) is 6 cells away: correct with (1 + 2^-0.3) / 2.
  const State start_good = m.start(0xFF);
  const RandomStream z(5, 9, Purpose::observation);
  constexpr int kDraws = 20000;
  int good = 0;
  for (int i = 0; i < kDraws; ++i) good += m.sample_observation(start_good, kFirstCheck + 3, z, i) == kObsGood ? 1 : 0;
  const double p = m.correct(start_good, 3);
  const double sd = std::sqrt(p * (1.0 - p) / kDraws);
  CHECK(std::fabs(static_cast<double>(good) / kDraws - p) < 5.0 * sd);
}

TEST_CASE("the hindsight value equals an exhaustive search over tours, and the bounds bracket it") {
  const RockSample78& m = rs78();
  // Up to four good rocks, at the start and at every rock's cell.
  const std::uint32_t configs[] = {0x00, 0x01, 0x80, 0x09, 0x30, 0x47, 0xA5, 0x1E, 0xC3};
  for (const std::uint32_t good : configs) {
    for (int c = -1; c < 8; ++c) {
      const Cell cell = c < 0 ? m.map().start : m.map().rocks[c];
      const State x{cell.x, cell.y, static_cast<std::uint16_t>(good)};
      CHECK(m.known_value(x) == doctest::Approx(brute_force(m, cell.x, cell.y, good)).epsilon(1e-12));
      // Equal where walking east is the best tour, up to the rounding of two
      // products taken in another order.
      for (int k = 0; k < 12; ++k) CHECK(m.lower_bound(x, k) <= m.upper_bound(x, k) * (1.0 + 1e-14));
    }
  }
  // No good rock: the best is to exit, 6 moves east and the exit at t = 6.
  CHECK(m.known_value(m.start(0)) == doctest::Approx(10.0 * gamma_pow(6)).epsilon(1e-14));
  // h is W less the best rock-independent reward, after the last decision:
  // 10 gamma^6 / gamma at the start; in the east column the exit's 10 is
  // taken out (W - 10 = 0 with no good rock left).
  CHECK(m.terminal_value(m.start(0)) == doctest::Approx(10.0 * gamma_pow(5)).epsilon(1e-14));
  CHECK(m.terminal_value(State{6, 2, 0}) == 0.0);
  CHECK(m.terminal_value(State{6, 3, 0x08}) == doctest::Approx((10.0 + kGamma * 10.0 - 10.0) / kGamma).epsilon(1e-14));
  // Walking east pays the exit within 7 steps, and nothing is left after it.
  CHECK(m.lower_bound(m.start(0xFF), 7) == doctest::Approx(10.0 * gamma_pow(6)).epsilon(1e-14));
  CHECK(m.lower_bound(m.start(0xFF), 0) == m.terminal_value(m.start(0xFF)));
  const State exited{kExited, 3, 0xFF};
  CHECK(m.terminal_value(exited) == 0.0);
  CHECK(m.upper_bound(exited, 5) == 0.0);
  CHECK(m.lower_bound(exited, 5) == 0.0);
  // h within the range the focused planner bounds unexpanded subtrees by,
  // for both leaves, on every cell and a spread of rock sets.
  for (const RockSample78* model : {&rs78(), &model78_east()}) {
    const model::ValueRange range = model->terminal_value_range();
    for (const std::uint32_t good : {0x00u, 0x01u, 0x80u, 0xA5u, 0xFFu}) {
      for (int y = 0; y < 7; ++y) {
        for (const int x : {0, 1, 2, 3, 4, 5, 6, static_cast<int>(kExited)}) {
          const double h = model->terminal_value(
              State{static_cast<std::uint8_t>(x), static_cast<std::uint8_t>(y), static_cast<std::uint16_t>(good)});
          CHECK(range.lo <= h);
          CHECK(h <= range.hi);
        }
      }
    }
  }
  // (11, 11): a few states against the search.
  const RockSample1111& b = rs1111();
  for (const std::uint32_t good : {0x000u, 0x401u, 0x0F0u, 0x10Au}) {
    const State x = b.start(static_cast<std::uint16_t>(good));
    CHECK(b.known_value(x) == doctest::Approx(brute_force(b, 0, 5, good)).epsilon(1e-12));
  }
  // Always east from (0, 5): 10 moves, the exit at t = 10.
  CHECK(b.lower_bound(b.start(0x7FF), 11) == doctest::Approx(10.0 * gamma_pow(10)).epsilon(1e-14));
}

TEST_CASE("the conformance kit, with the frontier bounds") {
  const RockSample78& m = rs78();
  // Every rock's cell with several configurations, the start, the corners
  // (the walls), the east column (the exit) and the exited state.
  State states[24];
  int n = 0;
  for (int r = 0; r < 8; ++r) {
    states[n++] = State{m.map().rocks[r].x, m.map().rocks[r].y, static_cast<std::uint16_t>(0x5A ^ (1u << r))};
  }
  states[n++] = m.start(0x00);
  states[n++] = m.start(0xFF);
  states[n++] = State{0, 0, 0x33};
  states[n++] = State{6, 6, 0xCC};
  states[n++] = State{6, 0, 0x0F};
  states[n++] = State{0, 6, 0xF0};
  states[n++] = State{6, 3, 0x08};
  states[n++] = State{kExited, 3, 0x08};
  model::ConformanceOptions o;
  o.bound_steps = 8;
  o.blind_action = kEast;
  const model::ConformanceReport r = model::check_conformance(m, std::span<const State>(states, n), o);
  MESSAGE(r.message << " (" << r.comparisons << " comparisons)");
  CHECK(r.ok());
  // The lower bound is not that of another blind action: always north
  // earns -100 at the north wall, less than "always east" promises.
  o.blind_action = kNorth;
  const model::ConformanceReport north = model::check_conformance(m, std::span<const State>(states, n), o);
  CHECK(north.failed == model::Conformance::lower_bound);
  // With the rollout leaf (always east) the same hooks keep their contract.
  static const RockSample78 east(kMap78, Frontier::east);
  o.blind_action = kEast;
  const model::ConformanceReport e = model::check_conformance(east, std::span<const State>(states, n), o);
  MESSAGE(e.message << " (" << e.comparisons << " comparisons)");
  CHECK(e.ok());
}

TEST_CASE("the rollout leaf: h is always-east's value after one east step, and 0 in the east column") {
  static const RockSample78 m(kMap78, Frontier::east);
  for (const State x : {m.start(0xFF), State{4, 1, 0x0F}}) {
    const int moves = 6 - x.x;
    CHECK(m.east_value(x) == doctest::Approx(10.0 * gamma_pow(moves)).epsilon(1e-14));
    CHECK(m.terminal_value(x) == doctest::Approx(10.0 * gamma_pow(moves - 1)).epsilon(1e-14));
    // k east steps and then h: the exit's 10 gamma^m once the exit is within reach.
    CHECK(m.lower_bound(x, moves + 1) == doctest::Approx(10.0 * gamma_pow(moves)).epsilon(1e-14));
    CHECK(m.upper_bound(x, 3) == rs78().known_value(x) / kGamma);
  }
  CHECK(m.terminal_value(State{6, 6, 0x00}) == 0.0);
}
