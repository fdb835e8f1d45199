// LightDark1D for `sextant plan`, `run` and `bench suite` (apps/lightdark,
// docs/lightdark.md). `plan` and `run` plan on the model exactly as
// POMDPModels.jl defines it; the suite also runs the adaptive planner, QMDP
// and open-loop on the model with its terminal value (rows "...+h"): the same
// problem, with the known-position value at the planners' frontier, and the
// tree planners with frontier policies at the leaves (rows "...+p", also the
// problem `lightdark-policies` of plan and run).
#include "cli_common.hpp"
#include "model_pil.hpp"
#include "model_run.hpp"
#include "plan_session.hpp"
#include "problems.hpp"
#include "sextant/lightdark/firmware_profiles.hpp"
#include "sextant/lightdark/frontier_policies.hpp"
#include "sextant/lightdark/lightdark1d.hpp"
#include "suite_runner.hpp"

namespace sextant::cli {
namespace {

using lightdark::LightDark1D;
using lightdark::LightDark1DWithFrontierPolicies;
using lightdark::LightDark1DWithTerminalValue;
using lightdark::LightDarkState;

void refuse_inputs(const ProblemInput& input) {
  if (!input.pomdp.empty() || !input.scenario.empty()) {
    throw UsageError("--problem lightdark: takes no --scenario or --pomdp (the model is fixed; see apps/lightdark)");
  }
}

// Draw i of b0 = N(2, 3^2).
LightDarkState draw_start(const RandomStream& stream, std::uint32_t i) { return lightdark::StartDraw{}(stream, i); }

constexpr std::uint64_t kStartKey = 0x11D4A4Bull;

}  // namespace

namespace {

template <typename Model>
int plan_on(const Model& model, const ProblemInput& input, const SparseCliOptions& o) {
  refuse_inputs(input);
  // b0: N draws from N(2, 3^2), equally weighted, from the seed.
  sparse::ParticleBelief<LightDarkState, Profile::kMaxParticles> root;
  const RandomStream stream(o.seed, kStartKey, Purpose::problem);
  (void)root.assign_drawn(static_cast<std::size_t>(o.particles),
                          [&](std::size_t i) { return draw_start(stream, static_cast<std::uint32_t>(i)); });
  return plan_session(model, root, o);
}

// The closed loop: the true start is a draw of b0 from the seed; the filter's
// particles are other draws of it. The world keeps the end state once the
// robot has declared, so the steps after it pay nothing.
template <typename Model>
int run_on(const Model& model, const char* name, const ProblemInput& input, const SparseCliOptions& o, int steps) {
  refuse_inputs(input);
  const LightDarkState truth = draw_start(RandomStream(o.seed, kStartKey, Purpose::world), 0);
  return run_model_mission(name, model, draw_start, truth, o, steps);
}

const LightDark1D kPlain;
const LightDark1DWithFrontierPolicies kWithPolicies;

}  // namespace

int plan_lightdark(const ProblemInput& input, const SparseCliOptions& o) { return plan_on(kPlain, input, o); }
int run_lightdark(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  return run_on(kPlain, "lightdark", input, o, steps);
}

// The same problem with the frontier policies at the tree's leaves.
int plan_lightdark_policies(const ProblemInput& input, const SparseCliOptions& o) {
  return plan_on(kWithPolicies, input, o);
}
int run_lightdark_policies(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  return run_on(kWithPolicies, "lightdark-policies", input, o, steps);
}

// `run --profile mcu`: what the lightdark image runs (lightdark::McuFirmware),
// in process, from the same true start; the planner flags do not apply.
int run_lightdark_mcu(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  refuse_inputs(input);
  static const LightDark1D model;
  const LightDarkState truth = draw_start(RandomStream(o.seed, kStartKey, Purpose::world), 0);
  return run_firmware_profile<lightdark::McuFirmware>("lightdark", model, lightdark::StartDraw{}, truth, o, steps);
}

// `pil --problem lightdark`: the lightdark image behind the link, the model's world on the host.
int pil_lightdark(const ProblemInput& input, const PilOptions& o) {
  refuse_inputs(input);
  static const LightDark1D model;
  const LightDarkState truth = draw_start(RandomStream(o.seed, kStartKey, Purpose::world), 0);
  return pil_model_mission<lightdark::McuFirmware>("lightdark", "lightdark", model, truth, o);
}

namespace {

template <typename Model>
SuiteProblem<Model> suite_problem(const Model& model) {
  SuiteProblem<Model> p;
  p.name = "lightdark";
  p.model = &model;
  p.sample_initial = draw_start;
  p.done = [](const LightDarkState& x) { return LightDark1D::done(x); };
  p.success = [](const LightDarkState& x, int a) {
    return a == lightdark::kDeclare && !LightDark1D::done(x) && LightDark1D::declared_home(x);
  };
  p.depth = 3;
  p.obs_samples = 10;
  // The filter's particles too: transitions are deterministic, so nothing
  // spreads a filter's particles again, and with 50 the planners declare
  // wrongly more often, on a belief the filter has narrowed too far
  // (docs/lightdark.md).
  p.particles = 100;
  p.max_iterations = 200;
  p.max_steps = 60;  // 0.9^60 < 0.002: a declaration later than that is worth less than 0.02
  return p;
}

}  // namespace

std::vector<SuiteRow> suite_lightdark(const SuiteOptions& o) {
  static const LightDark1D plain;
  static const LightDark1DWithTerminalValue with_h;
  std::vector<SuiteRow> rows = run_suite_problem(suite_problem(plain), o);
  // The adaptive planner and the baselines that use a frontier value (QMDP,
  // open-loop) again, with the known-position value h there. The full
  // planner is left out of this variant only to keep the suite short.
  SuiteProblem<LightDark1DWithTerminalValue> h = suite_problem(with_h);
  h.planner_suffix = "+h";
  h.only_planners = {"adaptive", "qmdp", "open-loop"};
  const std::vector<SuiteRow> more = run_suite_problem(h, o);
  rows.insert(rows.end(), more.begin(), more.end());
  // The tree planners again, with the frontier policies at the leaves (rows
  // "...+p"): walks into the light and home that the tree may hand over to.
  SuiteProblem<LightDark1DWithFrontierPolicies> policies = suite_problem(kWithPolicies);
  policies.planner_suffix = "+p";
  policies.only_planners = {"adaptive", "full", "focused"};
  const std::vector<SuiteRow> with_p = run_suite_problem(policies, o);
  rows.insert(rows.end(), with_p.begin(), with_p.end());
  return rows;
}

}  // namespace sextant::cli
