// Precise beacon navigation for `sextant plan`, `run` and `bench suite`
// (apps/precise_beacon, docs/precise-beacon.md), on the planner capacities of
// precise_beacon::PreciseBeaconProfile (9 actions). The start is
// N((0, 0), 0.4^2 I): the true start of a mission and the robot's particles
// are independent draws of it.
#include <cstdint>

#include "cli_common.hpp"
#include "model_pil.hpp"
#include "model_run.hpp"
#include "plan_session.hpp"
#include "problems.hpp"
#include "sextant/precise_beacon/firmware_profiles.hpp"
#include "sextant/precise_beacon/precise_beacon_model.hpp"
#include "sextant/precise_beacon/precise_beacon_profile.hpp"
#include "suite_runner.hpp"

namespace sextant::cli {
namespace {

using precise_beacon::PreciseBeaconModel;
using precise_beacon::PreciseBeaconProfile;
using PbState = precise_beacon::State;

void refuse_inputs(const ProblemInput& input) {
  if (!input.pomdp.empty() || !input.scenario.empty()) {
    throw UsageError(
        "--problem precise-beacon: takes no --scenario or --pomdp (the layout is fixed; see apps/precise_beacon)");
  }
}

// Draw i of the start belief.
PbState draw_start(const RandomStream& stream, std::uint32_t i) { return precise_beacon::StartDraw{}(stream, i); }

constexpr std::uint64_t kStartKey = 0x9EC15EB0ull;

}  // namespace

int plan_precise_beacon(const ProblemInput& input, const SparseCliOptions& o) {
  refuse_inputs(input);
  static const PreciseBeaconModel model;
  sparse::ParticleBelief<PbState, PreciseBeaconProfile::kMaxParticles> root;
  const RandomStream stream(o.seed, kStartKey, Purpose::problem);
  (void)root.assign_drawn(static_cast<std::size_t>(o.particles),
                          [&](std::size_t i) { return draw_start(stream, static_cast<std::uint32_t>(i)); });
  return plan_session<PreciseBeaconModel, PreciseBeaconProfile>(model, root, o);
}

// The closed loop: the world's true start is a draw of the start belief from
// the seed; the mission ends once the robot has reached the goal or hit the
// wall (the model's terminal end state).
int run_precise_beacon(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  refuse_inputs(input);
  static const PreciseBeaconModel model;
  const PbState truth = draw_start(RandomStream(o.seed, kStartKey, Purpose::world), 0);
  return run_model_mission<PreciseBeaconModel, decltype(&draw_start), PreciseBeaconProfile>(
      "precise-beacon", model, &draw_start, truth, o, steps);
}

// `run --profile mcu`: what the precise-beacon image runs
// (precise_beacon::McuFirmware), in process, from the same true start.
int run_precise_beacon_mcu(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  refuse_inputs(input);
  static const PreciseBeaconModel model;
  const PbState truth = draw_start(RandomStream(o.seed, kStartKey, Purpose::world), 0);
  return run_firmware_profile<precise_beacon::McuFirmware>("precise-beacon", model, precise_beacon::StartDraw{}, truth,
                                                           o, steps);
}

// `pil --problem precise-beacon`: the precise_beacon image behind the link,
// the model's world on the host.
int pil_precise_beacon(const ProblemInput& input, const PilOptions& o) {
  refuse_inputs(input);
  static const PreciseBeaconModel model;
  const PbState truth = draw_start(RandomStream(o.seed, kStartKey, Purpose::world), 0);
  return pil_model_mission<precise_beacon::McuFirmware>("precise-beacon", "precise_beacon", model, truth, o);
}

std::vector<SuiteRow> suite_precise_beacon(const SuiteOptions& o) {
  static const PreciseBeaconModel model;
  SuiteProblem<PreciseBeaconModel> p;
  p.name = "precise-beacon";
  p.model = &model;
  p.sample_initial = draw_start;
  p.done = [](const PbState& x) { return PreciseBeaconModel::terminal(x); };
  // Scored on the state the action is taken in: the event states pay their
  // reward there, one step after the move that caused them.
  p.success = [](const PbState& x, int) { return x.status == precise_beacon::kReachedGoal; };
  p.collision = [](const PbState& x, int) { return x.status == precise_beacon::kCollided; };
  p.depth = 3;
  p.obs_samples = 8;
  p.particles = 50;
  p.max_iterations = 200;
  p.max_steps = 40;  // 0.95^40 < 0.13: a goal later than that is worth under 13
  return run_suite_problem<PreciseBeaconModel, PreciseBeaconProfile>(p, o);
}

}  // namespace sextant::cli
