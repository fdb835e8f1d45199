// LightDark1D's frontier policies (frontier_policies.hpp): the blind walks are
// worth exactly what the model pays for them; each read policy's value is a
// lower bound on its return, measured by running the policy on the model;
// and the planners' leaves take the policies as extra options without losing
// what the adaptive planner guarantees: at tau_Z it equals the full planner,
// and refining from tau_O ends at the full planner's numbers; the focused
// planner's bounds bracket the full planner's values with them.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <memory>

#include "adaptive_matches_full.hpp"
#include "focused_matches_full.hpp"
#include "same_value.hpp"
#include "sextant/base/random.hpp"
#include "sextant/lightdark/firmware_profiles.hpp"
#include "sextant/lightdark/frontier_policies.hpp"
#include "sextant/model/conformance.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_mcu.hpp"
#include "sparse_params.hpp"

using namespace sextant;
using namespace sextant::lightdark;

namespace {

using Model = LightDark1DWithFrontierPolicies;
static_assert(model::HasFrontierPolicies<Model>);
static_assert(Model::frontier_policy_count() <= model::kMaxFrontierPolicies);

LightDarkState at(double y, int done = 0) { return LightDarkState{y, done, 0}; }
using test::same;

struct ReadRun {
  bool correct = false;
  double value = 0.0;  // the discounted return
};

// Read policy q (steps right or left, read, walk back round(reading),
// declare) from x, run on the model with the reading of `stream` draw `i`.
ReadRun run_read_policy(const Model& m, LightDarkState x, int q, const RandomStream& stream, std::uint32_t i) {
  const int steps = q < kReadRightPolicies ? q + 1 : q - kReadRightPolicies + 1;
  const int move = q < kReadRightPolicies ? kRight : kLeft;
  double discount = 1.0;
  for (int t = 0; t < steps; ++t) {
    x = m.apply(x, move, 0);
    discount *= m.discount();
  }
  const double o = m.sample_observation(x, move, stream, i);
  const long n = std::lround(o);
  for (long t = 0; t < (n < 0 ? -n : n); ++t) {
    x = m.apply(x, n > 0 ? kLeft : kRight, 0);
    discount *= m.discount();
  }
  const double r = m.reward(x, kDeclare);
  return {r > 0.0, discount * r};
}

using Profile = sparse::McuProfile;

sparse::SparseParams params(int depth, std::uint64_t seed) { return test::sparse_params(depth, 4, 16, seed); }

sparse::ParticleBelief<LightDarkState, Profile::kMaxParticles> start_belief(std::uint64_t seed) {
  sparse::ParticleBelief<LightDarkState, Profile::kMaxParticles> b;
  const RandomStream stream(seed, 0x51A7u, Purpose::problem);
  (void)b.assign_drawn(16, [&](std::size_t i) { return StartDraw{}(stream, static_cast<std::uint32_t>(i)); });
  return b;
}

}  // namespace

TEST_CASE("LightDark1D's blind frontier walks are worth gamma^|j| (+10 or -10); the end state nothing") {
  const Model m;
  for (int b = 0; b < kBlindPolicies; ++b) {
    const int j = kBlindSteps[b];
    for (const double y : {-3.5, -0.2, 0.4, 2.0, 3.7, 6.0}) {
      CAPTURE(j);
      CAPTURE(y);
      const double home = std::fabs(y + j) < 1.0 ? 10.0 : -10.0;
      CHECK(m.frontier_policy_value(at(y), kReadPolicies + b) ==
            doctest::Approx(std::pow(0.9, std::abs(j)) * home).epsilon(1e-12));
    }
  }
  for (int q = 0; q < Model::frontier_policy_count(); ++q) CHECK(same(m.frontier_policy_value(at(2.0, 1), q), 0.0));
}

TEST_CASE("each read policy's value is a lower bound on the return of running it on the model") {
#ifdef SEXTANT_TEST_ON_MCU
  constexpr std::uint32_t kRuns = 2000;
#else
  constexpr std::uint32_t kRuns = 40000;
#endif
  const Model m;
  const RandomStream stream(7, 0xF00Du, Purpose::observation);
  for (int q = 0; q < kReadPolicies; ++q) {
    for (const double y : {-2.0, 0.3, 2.0, 2.6, 4.0, 5.5, 7.2}) {
      CAPTURE(q);
      CAPTURE(y);
      // The two parts the bound computes exactly, against the policy run on
      // the model: P(correct) and E[discounted reward of a correct declaration].
      double hits = 0.0, paid = 0.0, paid_squares = 0.0, ret = 0.0, ret_squares = 0.0;
      for (std::uint32_t i = 0; i < kRuns; ++i) {
        const ReadRun r = run_read_policy(m, at(y), q, stream, i + 100'000u * static_cast<std::uint32_t>(q));
        const double correct_value = r.correct ? r.value : 0.0;
        hits += r.correct ? 1.0 : 0.0;
        paid += correct_value;
        paid_squares += correct_value * correct_value;
        ret += r.value;
        ret_squares += r.value * r.value;
      }
      const double n = kRuns;
      const double p = hits / n;
      // (Standard errors floored at one run's worth: a rare outcome may not occur.)
      const double p_se = std::sqrt((p * (1.0 - p) + 1.0 / n) / n);
      const double v = paid / n;
      const double v_se = std::sqrt((paid_squares / n - v * v + 100.0 / n) / n);
      const double mean = ret / n;
      const double mean_se = std::sqrt((ret_squares / n - mean * mean + 100.0 / n) / n);
      const int steps = q < kReadRightPolicies ? q + 1 : q - kReadRightPolicies + 1;
      const double read_at = q < kReadRightPolicies ? y + steps : y - steps;
      const auto outcome = m.read_outcome(read_at, steps);
      CHECK(std::fabs(outcome.correct - p) <= 4.0 * p_se);
      CHECK(std::fabs(outcome.correct_value - v) <= 4.0 * v_se);
      // The bound: below the mean return (its wrong declarations at their
      // worst), and above -10.
      const double bound = m.frontier_policy_value(at(y), q);
      CHECK(bound <= mean + 4.0 * mean_se);
      CHECK(bound >= -10.0);
    }
  }
  // Reading in the light (sigma(5) = 0.01): the walk home is certain, so the
  // bound is the return itself: three steps right, five back, a correct declaration.
  CHECK(m.frontier_policy_value(at(2.0), 2) == doctest::Approx(10.0 * std::pow(0.9, 8)).epsilon(1e-9));
}

TEST_CASE("LightDark1D with frontier policies passes the conformance kit") {
  const LightDarkState states[] = {at(-4.0), at(-0.5), at(0.0), at(2.0), at(5.0), at(9.0), at(0.3, 1)};
  const model::ConformanceReport r = model::check_conformance(Model{}, std::span<const LightDarkState>(states));
  INFO(r.message);
  CHECK(r.ok());
}

TEST_CASE("with frontier policies, adaptive at tau_Z equals full, and refinement from tau_O ends there") {
  const Model m;
  for (const int depth : {1, 2, 3}) {
    for (const std::uint64_t seed : {3u, 11u}) {
      CAPTURE(depth);
      CAPTURE(seed);
      // The MCU profile stores the tree to depth 2: deeper trees keep some
      // simplified nodes, so only those are refined to the end.
      const auto refine = depth > Profile::kMaxStoredDepth ? test::Refine::no : test::Refine::yes;
      (void)test::check_adaptive_matches_full<Model, Profile>(m, start_belief(seed), params(depth, seed), refine);
    }
  }
}

TEST_CASE("the frontier policies value the detour into the light; the plain leaf does not") {
  const LightDark1D plain;
  const Model with_policies;
  const auto root = start_belief(5);
  const sparse::SparseParams p = params(2, 5);
  auto full_plain = std::make_unique<sparse::FullSparsePlanner<LightDark1D, Profile>>();
  auto full_policies = std::make_unique<sparse::FullSparsePlanner<Model, Profile>>();
  const auto q0 = full_plain->plan(plain, root, p);
  const auto q1 = full_policies->plan(with_policies, root, p);
  REQUIRE(q0.status == Status::ok);
  REQUIRE(q1.status == Status::ok);
  // An option more at every leaf: no value falls, and walking right (toward
  // the light) gains.
  for (int a = 0; a < q0.num_actions; ++a) CHECK(q1.q[a] >= q0.q[a]);
  CHECK(q1.q[kRight] > q0.q[kRight]);
  CHECK(q1.q[kRight] > q1.q[kDeclare]);
}

TEST_CASE("with frontier policies, focused bounds bracket the full planner's Q, and a certified action is its") {
  const Model m;
  auto focused = std::make_unique<sparse::FocusedSparsePlanner<Model, Profile>>();
  auto full = std::make_unique<sparse::FullSparsePlanner<Model, Profile>>();
  const NoDeadline none;
  test::Tally tally;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const auto root = start_belief(seed);
    for (const int depth : {1, 2, 3}) {
      test::check_against_full(*focused, *full, m, root, params(depth, seed), none, tally);
      const test::CountdownDeadline soon(static_cast<int>(seed % 4));
      test::check_against_full(*focused, *full, m, root, params(depth, seed), soon, tally);
    }
  }
  MESSAGE("light-dark with policies: " << tally.certified << " of " << tally.sessions << " sessions certified, "
                                       << tally.deadline << " cut short");
  CHECK(tally.certified >= tally.sessions / 2);  // the certificate check is not vacuous
  CHECK(tally.deadline > 0);
}
