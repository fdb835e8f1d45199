// LightDark2D for `sextant plan`, `run` and `bench suite` (apps/lightdark2d,
// docs/lightdark2d.md). `plan` and `run` plan on the model itself
// (`lightdark2d`) or with the frontier policies at the tree's leaves
// (`lightdark2d-policies`); the suite also runs the adaptive planner, QMDP and
// open-loop with the known-position value at the frontier (rows "...+h"), and
// the tree planners with the frontier policies (rows "...+p"). The true start
// of a mission and the robot's particles are independent draws of the start
// belief.
#include <cstdint>

#include "cli_common.hpp"
#include "model_pil.hpp"
#include "model_run.hpp"
#include "plan_session.hpp"
#include "problems.hpp"
#include "sextant/lightdark2d/firmware_profiles.hpp"
#include "sextant/lightdark2d/frontier_policies.hpp"
#include "sextant/lightdark2d/lightdark2d.hpp"
#include "suite_runner.hpp"

namespace sextant::cli {
namespace {

using lightdark2d::LightDark2D;
using lightdark2d::LightDark2DWithFrontierPolicies;
using lightdark2d::LightDark2DWithTerminalValue;
using Ld2State = lightdark2d::State;

void refuse_inputs(const ProblemInput& input) {
  if (!input.pomdp.empty() || !input.scenario.empty()) {
    throw UsageError(
        "--problem lightdark2d: takes no --scenario or --pomdp (the layout is fixed; see apps/lightdark2d)");
  }
}

Ld2State draw_start(const RandomStream& stream, std::uint32_t i) { return lightdark2d::StartDraw{}(stream, i); }

constexpr std::uint64_t kStartKey = 0x11D42D0ull;

template <typename Model>
int plan_on(const Model& model, const ProblemInput& input, const SparseCliOptions& o) {
  refuse_inputs(input);
  // b0: N draws of the start belief, equally weighted, from the seed.
  sparse::ParticleBelief<Ld2State, Profile::kMaxParticles> root;
  const RandomStream stream(o.seed, kStartKey, Purpose::problem);
  (void)root.assign_drawn(static_cast<std::size_t>(o.particles),
                          [&](std::size_t i) { return draw_start(stream, static_cast<std::uint32_t>(i)); });
  return plan_session(model, root, o);
}

// The closed loop: the world's true start is a draw of the start belief from
// the seed; the mission ends once the robot has reached the goal or hit
// something (the model's end state).
template <typename Model>
int run_on(const Model& model, const char* name, const ProblemInput& input, const SparseCliOptions& o, int steps) {
  refuse_inputs(input);
  const Ld2State truth = draw_start(RandomStream(o.seed, kStartKey, Purpose::world), 0);
  return run_model_mission(name, model, &draw_start, truth, o, steps);
}

const LightDark2D& plain_model() {
  static const LightDark2D model;
  return model;
}
const LightDark2DWithFrontierPolicies& policies_model() {
  static const LightDark2DWithFrontierPolicies model;
  return model;
}

template <typename Model>
SuiteProblem<Model> suite_problem(const Model& model) {
  SuiteProblem<Model> p;
  p.name = "lightdark2d";
  p.model = &model;
  p.sample_initial = draw_start;
  p.done = [](const Ld2State& x) { return LightDark2D::terminal(x); };
  // Scored on the state the action is taken in: the event states pay their
  // reward there, one step after the move that caused them.
  p.success = [](const Ld2State& x, int) { return x.status == lightdark2d::kReachedGoal; };
  p.collision = [](const Ld2State& x, int) { return x.status == lightdark2d::kCollided; };
  // With the policies at the leaves a depth-2 tree suffices: the policies
  // look beyond it (docs/lightdark2d.md).
  p.depth = 2;
  p.obs_samples = 8;
  p.particles = 100;
  p.max_iterations = 200;
  p.max_steps = 50;  // 0.95^50 < 0.08: a goal later than that is worth under 8
  return p;
}

}  // namespace

int plan_lightdark2d(const ProblemInput& input, const SparseCliOptions& o) { return plan_on(plain_model(), input, o); }
int run_lightdark2d(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  return run_on(plain_model(), "lightdark2d", input, o, steps);
}

// The same problem with the frontier policies at the tree's leaves.
int plan_lightdark2d_policies(const ProblemInput& input, const SparseCliOptions& o) {
  return plan_on(policies_model(), input, o);
}
int run_lightdark2d_policies(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  return run_on(policies_model(), "lightdark2d-policies", input, o, steps);
}

// `run --problem lightdark2d-policies --profile mcu`: what the lightdark2d
// image runs (lightdark2d::McuFirmware), in process, from the same true start.
int run_lightdark2d_mcu(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  refuse_inputs(input);
  const Ld2State truth = draw_start(RandomStream(o.seed, kStartKey, Purpose::world), 0);
  return run_firmware_profile<lightdark2d::McuFirmware>("lightdark2d-policies", policies_model(),
                                                        lightdark2d::StartDraw{}, truth, o, steps);
}

// `pil --problem lightdark2d-policies`: the lightdark2d image behind the
// link, the model's world on the host.
int pil_lightdark2d(const ProblemInput& input, const PilOptions& o) {
  refuse_inputs(input);
  const Ld2State truth = draw_start(RandomStream(o.seed, kStartKey, Purpose::world), 0);
  return pil_model_mission<lightdark2d::McuFirmware>("lightdark2d-policies", "lightdark2d", policies_model(), truth, o);
}

std::vector<SuiteRow> suite_lightdark2d(const SuiteOptions& o) {
  static const LightDark2DWithTerminalValue with_h;
  std::vector<SuiteRow> rows = run_suite_problem(suite_problem(plain_model()), o);
  // The adaptive planner and the baselines that use a frontier value (QMDP,
  // open-loop) again, with the known-position value h there: QMDP proper.
  SuiteProblem<LightDark2DWithTerminalValue> h = suite_problem(with_h);
  h.planner_suffix = "+h";
  h.only_planners = {"adaptive", "qmdp", "open-loop"};
  const std::vector<SuiteRow> more = run_suite_problem(h, o);
  rows.insert(rows.end(), more.begin(), more.end());
  // The tree planners with the frontier policies at the leaves (rows "+p").
  SuiteProblem<LightDark2DWithFrontierPolicies> policies = suite_problem(policies_model());
  policies.planner_suffix = "+p";
  policies.only_planners = {"adaptive", "full", "focused"};
  const std::vector<SuiteRow> with_p = run_suite_problem(policies, o);
  rows.insert(rows.end(), with_p.begin(), with_p.end());
  return rows;
}

}  // namespace sextant::cli
