// LightDark2D (apps/lightdark2d): the rewards of fixed move sequences, the
// reading's noise in and out of the light, the collision geometry, the
// known-position value, the conformance kit for the three models, and the
// frontier policies: each policy's value is a lower bound on its return,
// measured by running the policy on the model from sampled states, and the
// planners take the policies without losing what the adaptive planner
// guarantees.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>

#include "adaptive_matches_full.hpp"
#include "same_result.hpp"
#include "sextant/base/random.hpp"
#include "sextant/lightdark2d/frontier_policies.hpp"
#include "sextant/lightdark2d/lightdark2d.hpp"
#include "sextant/model/conformance.hpp"
#include "sextant/sparse/profile_mcu.hpp"

using namespace sextant;
using namespace sextant::lightdark2d;

namespace {

using Policies = LightDark2DWithFrontierPolicies;

State at(double x, double y, std::int32_t status = kActive) { return State{x, y, status, 0}; }
constexpr sparse::NormalPair kNoNoise{0.0, 0.0};
using test::same;

// The discounted return of flying `actions` without motion noise from x, and
// the state it ends in (an event pays on the state after the move, then the
// end state pays 0).
struct Flight {
  double ret = 0.0;
  State last;
};
template <std::size_t K>
Flight fly(const LightDark2D& m, State x, const int (&actions)[K]) {
  Flight f;
  double g = 1.0;
  for (const int a : actions) {
    f.ret += g * m.reward(x, a);
    g *= m.discount();
    x = m.apply(x, a, kNoNoise);
  }
  f.ret += g * m.reward(x, 0);
  f.last = x;
  return f;
}

// One run of frontier policy q from x on the model: every move by the
// model's step on its own stream, the reading by its sample_observation.
// Returns the discounted return, the state's rewards counted as the planners
// count them (an event state pays its reward, then nothing).
class PolicyRun {
 public:
  PolicyRun(const Policies& m, State x, std::uint64_t seed) : m_(m), x_(x), seed_(seed) {}

  double run(int q) {
    if (q < kReadPolicies) {
      const int first = kReadSteps[q];
      const int a = first > 0 ? kEast : kWest;
      for (int t = 0; t < (first > 0 ? first : -first); ++t) move(a);
      if (x_.status == kActive) {
        const Observation z = m_.sample_observation(x_, a, RandomStream(seed_, 0x0B5u, Purpose::observation), 0);
        const long n = std::lround(z.x - kGapAxis);
        for (long t = 0; t < (n < 0 ? -n : n); ++t) move(n > 0 ? kWest : kEast);
      }
    } else {
      const int j = kBlindSteps[q - kReadPolicies];
      for (int t = 0; t < (j < 0 ? -j : j); ++t) move(j > 0 ? kEast : kWest);
    }
    for (int t = 0; t < 200 && x_.status == kActive; ++t) move(kNorth);
    if (x_.status != kActive) ret_ += g_ * m_.reward(x_, 0);
    return ret_;
  }

 private:
  void move(int a) {
    if (x_.status != kActive) return;
    ret_ += g_ * m_.reward(x_, a);
    g_ *= m_.discount();
    x_ = m_.step(x_, a, RandomStream(seed_, 0x3017u, Purpose::transition), step_++);
  }

  const Policies& m_;
  State x_;
  std::uint64_t seed_;
  std::uint32_t step_ = 0;
  double ret_ = 0.0, g_ = 1.0;
};

}  // namespace

TEST_CASE("LightDark2D: a fixed move sequence earns exactly its step costs and the goal's or the wall's reward") {
  const LightDark2D m;
  const double g = kDiscount;
  // From (2, 1.5) six moves north end at (2, 7.5), inside the goal; the
  // seventh action ends the episode.
  const int north6[] = {kNorth, kNorth, kNorth, kNorth, kNorth, kNorth, kNorth};
  const Flight home = fly(m, at(2.0, 1.5), north6);
  double expected = 0.0;
  for (int t = 0; t < 6; ++t) expected -= std::pow(g, t);
  expected += 100.0 * std::pow(g, 6);
  CHECK(home.ret == doctest::Approx(expected).epsilon(1e-12));
  CHECK(home.last.status == kEnded);
  // From (4.2, 1.5), east of the gap: the fourth move north meets the wall.
  const Flight wall = fly(m, at(4.2, 1.5), north6);
  CHECK(wall.ret == doctest::Approx(-1.0 - g - g * g - g * g * g - 100.0 * g * g * g * g).epsilon(1e-12));
  // A detour: east, back west, north: 4 + 4 + 6 moves.
  const int detour[] = {kEast, kEast,  kEast,  kEast,  kWest,  kWest,  kWest,
                        kWest, kNorth, kNorth, kNorth, kNorth, kNorth, kNorth};
  const Flight round_trip = fly(m, at(2.0, 1.5), detour);
  expected = 0.0;
  for (int t = 0; t < 14; ++t) expected -= std::pow(g, t);
  expected += 100.0 * std::pow(g, 14);
  CHECK(round_trip.ret == doctest::Approx(expected).epsilon(1e-12));
  // Event and end states: +100, -100 and 0 under every action, and every action ends them.
  for (int a = 0; a < kNumActions; ++a) {
    CHECK(same(m.reward(at(2.0, 7.0, kReachedGoal), a), kGoalReward));
    CHECK(same(m.reward(at(4.0, 4.0, kCollided), a), kCollisionReward));
    CHECK(same(m.reward(at(2.0, 7.0, kEnded), a), 0.0));
    CHECK(m.apply(at(2.0, 7.0, kReachedGoal), a, kNoNoise).status == kEnded);
    CHECK(m.apply(at(2.0, 7.0, kEnded), a, kNoNoise).status == kEnded);
  }
}

TEST_CASE("LightDark2D: the reading is sharp in the light band and poor in the dark") {
  CHECK(same(light_sigma(10.5), kLitStd));
  CHECK(same(light_sigma(8.0), kLitStd));
  CHECK(same(light_sigma(13.0), kLitStd));
  CHECK(light_sigma(7.0) == doctest::Approx(1.15));
  CHECK(light_sigma(14.0) == doctest::Approx(1.15));
  CHECK(light_sigma(6.0) == doctest::Approx(4.15));
  // The flat dark: the start, the gap and both its sides.
  CHECK(same(light_sigma(4.8), kDarkStd));
  CHECK(same(light_sigma(2.0), kDarkStd));
  CHECK(same(light_sigma(-4.0), kDarkStd));
#ifdef SEXTANT_TEST_ON_MCU
  constexpr std::uint32_t kDraws = 2000;
#else
  constexpr std::uint32_t kDraws = 20000;
#endif
  const LightDark2D m;
  for (const double x : {2.0, 7.0, 9.0}) {
    CAPTURE(x);
    const State s = at(x, 2.0);
    const RandomStream stream(4, 0x5E5u, Purpose::observation);
    double sum = 0.0, squares = 0.0, sum_y = 0.0;
    for (std::uint32_t i = 0; i < kDraws; ++i) {
      const Observation z = m.sample_observation(s, kEast, stream, i);
      sum += z.x - x;
      squares += (z.x - x) * (z.x - x);
      sum_y += z.y - 2.0;
      CHECK(z.status == kActive);
    }
    const double n = kDraws, sd = light_sigma(x);
    CHECK(std::fabs(sum / n) < 5.0 * sd / std::sqrt(n));
    CHECK(std::fabs(sum_y / n) < 5.0 * sd / std::sqrt(n));
    CHECK(std::sqrt(squares / n) == doctest::Approx(sd).epsilon(0.05));
  }
  // The likelihood is the 2-D Gaussian's, with the status's penalty.
  const State s = at(7.0, 2.0);
  const Observation z{7.5, 1.0, kActive, 0};
  const double sd = light_sigma(7.0);
  const double expected = -0.5 * (0.25 + 1.0) / (sd * sd) - 2.0 * std::log(sd) - std::log(2.0 * std::numbers::pi);
  CHECK(m.log_observation(z, s, kEast) == doctest::Approx(expected).epsilon(1e-12));
  const Observation bumped{7.5, 1.0, kCollided, 0};
  CHECK(m.log_observation(bumped, s, kEast) == doctest::Approx(expected + kLogStatusMismatch).epsilon(1e-12));
}

TEST_CASE("LightDark2D: collisions are the wall's two boxes and the area's edge; the gap is free") {
  const LightDark2D m;
  // North through the gap, and into both boxes of the wall.
  CHECK(!move_collides(2.0, 4.5, 2.0, 5.5));
  CHECK(!move_collides(0.6, 4.5, 0.6, 5.5));
  CHECK(!move_collides(3.4, 5.5, 3.4, 6.5));
  CHECK(move_collides(0.4, 4.5, 0.4, 5.5));
  CHECK(move_collides(3.6, 4.5, 3.6, 5.5));
  CHECK(move_collides(3.5, 4.5, 3.5, 5.5));  // the edge belongs to the wall
  // A move that clips the wall's corner while drifting, and one that does not reach it.
  CHECK(move_collides(3.2, 4.5, 3.6, 5.1));
  CHECK(!move_collides(3.2, 4.5, 3.6, 4.9));
  // East and west inside the wall's rows: only within the gap.
  CHECK(!move_collides(1.0, 5.5, 2.0, 5.5));
  CHECK(move_collides(3.0, 5.5, 4.0, 5.5));
  // Leaving the area.
  CHECK(move_collides(14.5, 2.0, 15.5, 2.0));
  CHECK(move_collides(2.0, -0.5, 2.0, -1.5));
  CHECK(!move_collides(14.0, 2.0, 15.0, 2.0));
  // Through the model: a noisy move into the wall sets the collided status,
  // into the goal the reached one.
  CHECK(m.apply(at(4.0, 4.5), kNorth, kNoNoise).status == kCollided);
  CHECK(m.apply(at(2.0, 6.5), kNorth, kNoNoise).status == kReachedGoal);
  CHECK(m.apply(at(2.0, 4.5), kNorth, sparse::NormalPair{60.0, 0.0}).status == kCollided);  // drifts 1.8 m east
  CHECK(m.apply(at(2.0, 4.5), kNorth, kNoNoise).status == kActive);
}

TEST_CASE("LightDark2D: the start is in free space south of the wall; the known-position value") {
  const RandomStream stream(9, 0x57A7u, Purpose::problem);
  for (std::uint32_t i = 0; i < 2000; ++i) {
    const State x = StartDraw{}(stream, i);
    CHECK(in_box(x.x, x.y, kStartRegion));
    CHECK(x.status == kActive);
  }
  CHECK(known_position_moves(2.0, 1.5) == 6);
  CHECK(known_position_moves(5.0, 1.5) == 8);   // two west (x = 3), six north
  CHECK(known_position_moves(-1.2, 1.5) == 8);  // two east (x = 0.8), six north
  CHECK(known_position_moves(2.0, 10.5) == 1);
  const LightDark2DWithTerminalValue h;
  const double g = kDiscount;
  CHECK(h.terminal_value(at(2.0, 1.5)) == doctest::Approx(100.0 * std::pow(g, 5) - (1.0 - std::pow(g, 5)) / (1.0 - g)));
  CHECK(same(h.terminal_value(at(2.0, 7.0, kReachedGoal)), 0.0));
  CHECK(same(h.terminal_value(at(4.0, 4.0, kCollided)), 0.0));
}

TEST_CASE("LightDark2D and its variants pass the conformance kit") {
  const State states[] = {at(2.0, 1.5),
                          at(-3.0, 0.0),
                          at(9.0, 2.0),
                          at(4.9, 4.6),
                          at(3.3, 4.7),
                          at(2.0, 5.5),
                          at(1.0, 6.6),
                          at(14.6, 1.0),
                          at(2.0, 8.0, kReachedGoal),
                          at(4.0, 5.0, kCollided),
                          at(2.0, 8.0, kEnded)};
  const std::span<const State> span(states);
  // So the kit also checks the split likelihood against log_observation.
  static_assert(model::HasLikelihoodTerms<LightDark2D> && model::HasLikelihoodTerms<LightDark2DWithTerminalValue>);
  const model::ConformanceReport plain = model::check_conformance(LightDark2D{}, span);
  INFO(plain.message);
  CHECK(plain.ok());
  const model::ConformanceReport with_h = model::check_conformance(LightDark2DWithTerminalValue{}, span);
  INFO(with_h.message);
  CHECK(with_h.ok());
  const model::ConformanceReport with_p = model::check_conformance(Policies{}, span);
  INFO(with_p.message);
  CHECK(with_p.ok());
}

TEST_CASE("each frontier policy's value is a lower bound on the return of running it on the model") {
#ifdef SEXTANT_TEST_ON_MCU
  constexpr std::uint32_t kRuns = 300;
#else
  constexpr std::uint32_t kRuns = 4000;
#endif
  const Policies m;
  // Starts in the dark, at the light's edge, in it, near the wall, in the gap
  // and beside the goal, and four drawn from the start belief.
  std::array<State, 15> starts = {at(2.0, 1.5), at(-1.3, 0.4), at(4.6, 2.2), at(7.4, 1.1), at(8.7, 3.1), at(10.2, 0.2),
                                  at(3.2, 4.6), at(1.4, 5.6),  at(0.9, 6.5), at(9.6, 2.6), at(5.3, 3.0)};
  const RandomStream start_stream(12, 0x57A7u, Purpose::problem);
  for (std::uint32_t i = 0; i < 4; ++i) starts[11 + i] = StartDraw{}(start_stream, i);
  int useful = 0;
  for (const State& x : starts) {
    for (int q = 0; q < Policies::frontier_policy_count(); ++q) {
      CAPTURE(x.x);
      CAPTURE(x.y);
      CAPTURE(q);
      double sum = 0.0, squares = 0.0;
      for (std::uint32_t i = 0; i < kRuns; ++i) {
        PolicyRun run(m, x, 1000u * static_cast<std::uint64_t>(q) + i);
        const double r = run.run(q);
        sum += r;
        squares += r * r;
      }
      const double n = kRuns;
      const double mean = sum / n;
      // (The standard error floored at one run's worth of spread: a rare failure may not occur.)
      const double se = std::sqrt((squares / n - mean * mean + 200.0 * 200.0 / n) / n);
      const double bound = m.frontier_policy_value(x, q);
      CHECK(bound <= mean + 4.0 * se);
      CHECK(bound >= Policies::worst_return());
      if (bound > 0.0) ++useful;
    }
  }
  // The bounds say something: many (start, policy) pairs are worth more than 0.
  CHECK(useful >= 15);
  // Tight where nothing is uncertain but the small motion noise: the blind
  // walk north from the gap's axis earns the five moves' return.
  CHECK(m.frontier_policy_value(at(2.0, 1.5), kReadPolicies + 7) ==
        doctest::Approx(Policies::arrival_value(6)).epsilon(0.01));
  // Reading in the light (one step east of x = 9.1, sigma 0.15): every state
  // of the bound's event reaches the goal; the walk is 1 + 9 sideways + 7 north at most.
  CHECK(m.frontier_policy_value(at(9.1, 1.5), 0) > 0.97 * Policies::arrival_value(17) - 0.03 * 96.0);
  // Reading in the dark is worth little.
  CHECK(m.frontier_policy_value(at(-2.0, 1.5), 0) < 0.0);
}

TEST_CASE("with frontier policies, adaptive at tau_Z equals full, and the detour east is valued above north") {
  const Policies m;
  using Profile = sparse::McuProfile;  // small enough for the M7 test board
  sparse::ParticleBelief<State, Profile::kMaxParticles> root;
  const RandomStream stream(5, 0x51A7u, Purpose::problem);
  (void)root.assign_drawn(32, [&](std::size_t i) { return StartDraw{}(stream, static_cast<std::uint32_t>(i)); });
  sparse::SparseParams p;
  p.depth = 2;
  p.obs_samples = 4;
  p.particles = 32;
  p.seed = 5;
  const auto q = test::check_adaptive_matches_full<Policies, Profile>(m, root, p, test::Refine::no);
  // The plain leaf (no policies) sees no goal within the tree from b0; the
  // policies make walking east (toward the light) the best root action.
  CHECK(q.q[kEast] > q.q[kNorth]);
  CHECK(q.q[kEast] > q.q[kWest]);
  CHECK(q.q[kEast] > q.q[kSouth]);
}
