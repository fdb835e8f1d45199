// The planner workspace is one object of known size (sizeof), for the default
// profile and the MCU profile; the MCU-sized planner for the beacon model
// (adaptive, with its particle belief and the model) fits comfortably within
// 512 KiB of RAM. Also: the MCU profile plans the default mission without heap.
#include <doctest/doctest.h>

#include <memory>

#include "alloc_guard.hpp"
#include "sextant/beacon/firmware_profiles.hpp"
#include "sextant/beacon/scenario.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_default.hpp"
#include "sextant/sparse/profile_mcu.hpp"

using namespace sextant;
using namespace sextant::sparse;
using beacon::BeaconModel;
using beacon::Point2;

using McuAdaptive = AdaptiveSparsePlanner<BeaconModel, McuProfile>;
using McuFull = FullSparsePlanner<BeaconModel, McuProfile>;
using DefaultAdaptive = AdaptiveSparsePlanner<BeaconModel, DefaultProfile>;
using DefaultFull = FullSparsePlanner<BeaconModel, DefaultProfile>;

// Everything the MCU mission holds in RAM besides the stack: the planner,
// the robot's belief (at the mcu firmware's filter capacity, larger than the
// planner's), the mission parameters.
constexpr std::size_t kMcuBudget = 512 * 1024;
constexpr std::size_t kMcuMissionBytes = sizeof(McuAdaptive) +
                                         sizeof(ParticleBelief<Point2, beacon::McuFirmware::kMaxFilterParticles>) +
                                         sizeof(beacon::Scenario);
static_assert(kMcuMissionBytes < kMcuBudget / 2, "the MCU profile must leave half of the 512 KiB free");

TEST_CASE("workspace sizes of the default and the MCU profile") {
  MESSAGE("default adaptive: " << sizeof(DefaultAdaptive) << " bytes, default full: " << sizeof(DefaultFull)
                               << " bytes, MCU adaptive: " << sizeof(McuAdaptive) << " bytes, MCU full: "
                               << sizeof(McuFull) << " bytes, MCU mission total: " << kMcuMissionBytes << " bytes");
  CHECK(sizeof(McuAdaptive) < 256 * 1024);
  CHECK(sizeof(McuFull) < 32 * 1024);
  // The default profile stores the whole d = 3, C = 50, |A| = 4 tree above the leaves.
  CHECK(DefaultProfile::kMaxPoolNodes >= 1 + 200 + 40000);
  CHECK(sizeof(DefaultAdaptive) < 32u * 1024 * 1024);
}

TEST_CASE("the MCU profile plans the default mission without heap and reports pool limits") {
  static McuAdaptive planner;  // static: as on the board, not on the stack
  static McuFull full;
  const beacon::Scenario m = beacon::default_scenario();
  const BeaconModel model(m.model);
  ParticleBelief<Point2, McuProfile::kMaxParticles> belief;
  REQUIRE(beacon::sample_initial_belief(m, 32, 3, belief) == Status::ok);
  SparseParams p;
  p.depth = 3;
  p.obs_samples = 16;
  p.particles = 32;
  p.strategy = Strategy::gap;
  p.seed = 11;
  McuAdaptive::Result r;
  McuFull::Result f;
  {
    test::AllocationGuard guard;
    r = planner.plan(model, belief, p);
    f = full.plan(model, belief, p);
    CHECK(guard.allocations() == 0);
  }
  CHECK(r.stored_nodes == 1 + 4 * 16);  // the MCU profile stores depth 2
  CHECK(r.outcome != Outcome::complete);
  CHECK(f.outcome == Outcome::complete);
  // Parameters beyond the profile are refused, not truncated.
  p.obs_samples = 17;
  CHECK(planner.plan(model, belief, p).status == Status::invalid_argument);
}
