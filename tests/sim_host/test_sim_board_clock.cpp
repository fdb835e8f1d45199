// The host board's clock: simulated time from the first cycle on, in both
// modes, so that `sextant run --deadline-ms` neither holds the robot on its
// first cycle nor changes an action when the deadline is never reached.
#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

#include "sextant/beacon/firmware_profiles.hpp"
#include "sextant/beacon/host/sim_board.hpp"
#include "sextant/beacon/scenario.hpp"

using namespace sextant;
using namespace sextant::beacon::host;

namespace {

firmware::MissionConfig small_config(std::uint64_t budget_us) {
  firmware::MissionConfig c = beacon::DefaultFirmware::config();
  c.planner.depth = 2;
  c.planner.obs_samples = 8;
  c.planner.particles = 8;
  c.filter_particles = 8;
  c.plan_budget_us = budget_us;
  return c;
}

LoopResult fly(std::uint64_t seed, bool realtime, std::uint64_t budget_us, int steps = 4) {
  const beacon::Scenario mission = beacon::default_scenario();
  auto fw = make_in_process_firmware(mission, ProfileKind::default_profile, sparse::PlannerKind::adaptive,
                                     small_config(budget_us), realtime);
  LoopOptions o;
  o.steps = steps;
  o.seed = seed;
  return run_closed_loop(mission, o, *fw);
}

}  // namespace

TEST_CASE("the realtime board reads simulated time: 0 before the first tick, never decreasing") {
  SimBoard board(true);
  CHECK(board.now_us() == 0);
  link::TickMsg tick;
  tick.time_us = 5'000'000;
  board.begin_cycle(tick);
  const std::uint64_t in_cycle = board.now_us();
  CHECK(in_cycle >= 5'000'000);
  CHECK(in_cycle < 6'000'000);
  board.end_cycle();
  CHECK(board.now_us() >= in_cycle);
  // A host tick behind what the clock already read (a cycle that overran its
  // period) must not make the clock step back.
  tick.time_us = 4'000'000;
  board.begin_cycle(tick);
  CHECK(board.now_us() >= in_cycle);
}

TEST_CASE("with a deadline, the first cycle plans and acts instead of holding") {
  const LoopResult r = fly(1, true, 100'000'000);
  REQUIRE(!r.actions.empty());
  CHECK(r.actions.front() >= 0);
  CHECK(r.holds == 0);
  for (const std::string& line : r.logs) CHECK(line.find("sensor lost") == std::string::npos);
}

TEST_CASE("a deadline the planner never reaches gives the same actions as no deadline") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    CAPTURE(seed);
    const LoopResult without = fly(seed, false, 500'000);
    const LoopResult with = fly(seed, true, 100'000'000);
    CHECK(with.actions == without.actions);
    CHECK(with.total_reward == without.total_reward);
  }
}

TEST_CASE("a deadline that always expires gives the best answer so far, never a hold") {
  const LoopResult r = fly(2, true, 1);
  CHECK(r.holds == 0);
  for (const int a : r.actions) CHECK(a >= 0);
}
