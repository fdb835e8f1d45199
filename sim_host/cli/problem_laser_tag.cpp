// Laser Tag for `sextant plan`, `run` and `bench suite` (apps/laser_tag,
// docs/laser-tag.md), on the planner capacities of
// laser_tag::LaserTagProfile. The robot knows its cell; its belief over the
// opponent's starts uniform over the free cells. `laser-tag` plans with the
// known-opponent value at the tree's frontier (the model's terminal value).
#include <cstdint>
#include <string>

#include "cli_common.hpp"
#include "model_pil.hpp"
#include "model_run.hpp"
#include "plan_session.hpp"
#include "problems.hpp"
#include "sextant/laser_tag/firmware_profiles.hpp"
#include "sextant/laser_tag/laser_tag_model.hpp"
#include "sextant/laser_tag/laser_tag_profile.hpp"
#include "suite_runner.hpp"

namespace sextant::cli {
namespace {

using laser_tag::LaserTagProfile;
using laser_tag::LaserTagWithKnownValue;
using LtState = laser_tag::State;

void refuse_inputs(const ProblemInput& input) {
  if (!input.pomdp.empty() || !input.scenario.empty()) {
    throw UsageError("--problem laser-tag: takes no --scenario or --pomdp (the map is fixed; see apps/laser_tag)");
  }
}

const LaserTagWithKnownValue& model() {
  static const LaserTagWithKnownValue m;
  return m;
}

using laser_tag::StartDraw;

constexpr std::uint64_t kStartKey = 0x1A5E75Dull;

}  // namespace

int plan_laser_tag(const ProblemInput& input, const SparseCliOptions& o) {
  refuse_inputs(input);
  static sparse::ParticleBelief<LtState, LaserTagProfile::kMaxParticles> root;
  const RandomStream stream(o.seed, kStartKey, Purpose::problem);
  (void)root.assign_drawn(static_cast<std::size_t>(o.particles),
                          [&](std::size_t i) { return StartDraw{}(stream, static_cast<std::uint32_t>(i)); });
  return plan_session<LaserTagWithKnownValue, LaserTagProfile>(model(), root, o);
}

// The closed loop: the opponent's true cell is draw 0 of the world's stream,
// the filter's particles other draws of the same uniform belief; the mission
// ends at the tag.
int run_laser_tag(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  refuse_inputs(input);
  const LtState truth = StartDraw{}(RandomStream(o.seed, kStartKey, Purpose::world), 0);
  return run_model_mission<LaserTagWithKnownValue, StartDraw, LaserTagProfile>("laser-tag", model(), StartDraw{}, truth,
                                                                               o, steps);
}

// `run --profile mcu`: what the laser_tag image runs (laser_tag::McuFirmware),
// in process, from the same start; the planner flags do not apply.
int run_laser_tag_mcu(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  refuse_inputs(input);
  const LtState truth = StartDraw{}(RandomStream(o.seed, kStartKey, Purpose::world), 0);
  return run_firmware_profile<laser_tag::McuFirmware>("laser-tag", model(), StartDraw{}, truth, o, steps);
}

// `pil --problem laser-tag`: the laser_tag image behind the link, the model's world on the host.
int pil_laser_tag(const ProblemInput& input, const PilOptions& o) {
  refuse_inputs(input);
  const LtState truth = StartDraw{}(RandomStream(o.seed, kStartKey, Purpose::world), 0);
  return pil_model_mission<laser_tag::McuFirmware>("laser-tag", "laser_tag", model(), truth, o);
}

// The suite's Laser Tag: episodes of at most 100 steps from a start drawn by
// the seed, ended by the tag; success is the tag.
std::vector<SuiteRow> suite_laser_tag(const SuiteOptions& o) {
  SuiteProblem<LaserTagWithKnownValue> p;
  p.name = "laser-tag";
  p.model = &model();
  p.sample_initial = StartDraw{};
  p.done = [](const LtState& x) { return laser_tag::LaserTagModel::terminal(x); };
  p.success = [](const LtState& x, int a) {
    return a == laser_tag::kTag && !laser_tag::LaserTagModel::terminal(x) && laser_tag::LaserTagModel::same_cell(x);
  };
  p.depth = 2;
  p.obs_samples = 8;
  p.particles = 200;
  p.max_iterations = 200;
  p.max_steps = 100;
  return run_suite_problem<LaserTagWithKnownValue, LaserTagProfile>(p, o);
}

}  // namespace sextant::cli
