// What the focused planner chooses when a deadline ends a session before one
// action is certified (docs/algorithm.md section 10, "The choice when nothing
// is certified"): the best estimate among the actions the leader does not
// beat. Cut short after one trial on seeded beacon sessions, that choice must
// be the full planner's action on the same samples more often than the leader
// (the best lower bound, the rule it replaces) is, and on most sessions. An
// expansion the deadline interrupts is given back.
#include <doctest/doctest.h>

#include <memory>

#include "countdown_deadline.hpp"
#include "on_mcu.hpp"
#include "sextant/base/deadline.hpp"
#include "sextant/base/outcome.hpp"
#include "sextant/beacon/scenario.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_default.hpp"
#include "sparse_params.hpp"

using namespace sextant;
using namespace sextant::sparse;
using beacon::BeaconModel;
using beacon::Point2;

namespace {

template <typename Result>
int best_lower_bound(const Result& r) {
  int l = 0;
  for (int a = 1; a < r.num_actions; ++a) l = r.lb[a] > r.lb[l] ? a : l;
  return l;
}

}  // namespace

TEST_CASE("cut short, the focused planner's estimate picks the full planner's action more often than its lower bound" *
          SEXTANT_SKIP_ON_MCU("builds the DefaultProfile planners on the heap")) {
  const beacon::Scenario mission = beacon::default_scenario();
  const BeaconModel model(mission.model);
  auto focused = std::make_unique<FocusedSparsePlanner<BeaconModel, DefaultProfile>>();
  auto full = std::make_unique<FullSparsePlanner<BeaconModel, DefaultProfile>>();
  ParticleBelief<Point2, DefaultProfile::kMaxParticles> root;
  int sessions = 0, cut_short = 0, estimate_agrees = 0, lower_bound_agrees = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    REQUIRE(beacon::sample_initial_belief(mission, 16, seed, root) == Status::ok);
    const SparseParams p = test::sparse_params(3, 8, 16, 1000 + seed, false);
    const auto f = full->plan(model, root, p);
    // One poll before the first trial and C - 1 between its children: the
    // next poll, before the second trial, ends the session.
    const test::CountdownDeadline one_trial(p.obs_samples);
    const auto r = focused->plan(model, root, p, one_trial);
    REQUIRE(r.status != Status::invalid_argument);
    ++sessions;
    if (r.certified) continue;
    ++cut_short;
    estimate_agrees += r.action == f.action ? 1 : 0;
    lower_bound_agrees += best_lower_bound(r) == f.action ? 1 : 0;
  }
  MESSAGE(cut_short << " of " << sessions << " sessions cut short after one trial: the estimate's choice is the full "
                    << "planner's on " << estimate_agrees << ", the best lower bound on " << lower_bound_agrees);
  REQUIRE(cut_short >= sessions / 2);  // the comparison below is about uncertified choices
  CHECK(estimate_agrees > lower_bound_agrees);
  CHECK(2 * estimate_agrees > cut_short);
}

TEST_CASE("an expansion the deadline interrupts is given back: the session ends with what it had before it" *
          SEXTANT_SKIP_ON_MCU("builds the DefaultProfile planners on the heap")) {
  const beacon::Scenario mission = beacon::default_scenario();
  const BeaconModel model(mission.model);
  auto focused = std::make_unique<FocusedSparsePlanner<BeaconModel, DefaultProfile>>();
  ParticleBelief<Point2, DefaultProfile::kMaxParticles> root;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    REQUIRE(beacon::sample_initial_belief(mission, 16, seed, root) == Status::ok);
    const SparseParams p = test::sparse_params(3, 8, 16, 2000 + seed, false);
    const test::CountdownDeadline before_first_trial(0);
    const auto before = focused->plan(model, root, p, before_first_trial);
    const std::uint64_t opened_before = focused->stats().opened_posteriors;
    // The first poll passes; the first trial's expansion reads an expired
    // deadline after `polls` of its C children.
    for (int polls = 1; polls < p.obs_samples; ++polls) {
      INFO("seed " << seed << ", deadline after " << polls << " children");
      const test::CountdownDeadline during_first_trial(polls);
      const auto r = focused->plan(model, root, p, during_first_trial);
      CHECK(r.outcome == Outcome::deadline);
      CHECK(focused->stats().expanded_nodes == 0);
      CHECK(focused->stats().opened_posteriors == opened_before);
      CHECK(r.stored_nodes == before.stored_nodes);
      CHECK(r.action == before.action);
      for (int a = 0; a < r.num_actions; ++a) {
        CHECK(r.lb[a] == before.lb[a]);
        CHECK(r.ub[a] == before.ub[a]);
        CHECK(r.q[a] == before.q[a]);
      }
    }
  }
}
