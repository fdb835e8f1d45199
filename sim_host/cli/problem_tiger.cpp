// Tiger for `sextant plan`: the hand-written generative model of apps/tiger
// (the smallest example of the model interface), from the uniform belief.
#include "cli_common.hpp"
#include "model_pil.hpp"
#include "model_run.hpp"
#include "plan_session.hpp"
#include "problems.hpp"
#include "sextant/tiger/firmware_profiles.hpp"
#include "sextant/tiger/tiger_model.hpp"
#include "suite_runner.hpp"

namespace sextant::cli {

int plan_tiger(const ProblemInput& input, const SparseCliOptions& o) {
  if (!input.pomdp.empty() || !input.scenario.empty()) {
    throw UsageError("--problem tiger: takes no --scenario or --pomdp (the model is fixed; see apps/tiger)");
  }
  const tiger::TigerModel model;
  // b0 uniform: the N particles split evenly, equally weighted (an odd N
  // puts the extra particle on tiger-left).
  sparse::ParticleBelief<int, Profile::kMaxParticles> root;
  (void)root.assign_drawn(static_cast<std::size_t>(o.particles), [](std::size_t i) { return static_cast<int>(i % 2); });
  return plan_session(model, root, o);
}

// The closed loop: the tiger starts behind the left door (the robot's belief
// is uniform); every opened door puts it back at random (the model's own
// transition), so a run of k steps scores the listening and opening policy.
int run_tiger(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  if (!input.pomdp.empty() || !input.scenario.empty()) {
    throw UsageError("--problem tiger: takes no --scenario or --pomdp (the model is fixed; see apps/tiger)");
  }
  static const tiger::TigerModel model;
  return run_model_mission("tiger", model, tiger::UniformTiger{}, tiger::kTigerLeft, o, steps);
}

// `run --profile mcu`: what the tiger image runs (tiger::McuFirmware), in
// process; the planner flags do not apply.
int run_tiger_mcu(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  if (!input.pomdp.empty() || !input.scenario.empty()) {
    throw UsageError("--problem tiger: takes no --scenario or --pomdp (the model is fixed; see apps/tiger)");
  }
  static const tiger::TigerModel model;
  return run_firmware_profile<tiger::McuFirmware>("tiger", model, tiger::UniformTiger{}, tiger::kTigerLeft, o, steps);
}

// `pil --problem tiger`: the tiger image behind the link, the model's world on the host.
int pil_tiger(const ProblemInput& input, const PilOptions& o) {
  if (!input.pomdp.empty() || !input.scenario.empty()) {
    throw UsageError("--problem tiger: takes no --scenario or --pomdp (the model is fixed; see apps/tiger)");
  }
  static const tiger::TigerModel model;
  return pil_model_mission<tiger::McuFirmware>("tiger", "tiger", model, tiger::kTigerLeft, o);
}

// The suite's Tiger: episodes of 20 steps from a tiger placed by the seed
// (every opened door places it again), no end state; the return is the score.
std::vector<SuiteRow> suite_tiger(const SuiteOptions& o) {
  static const tiger::TigerModel model;
  SuiteProblem<tiger::TigerModel> p;
  p.name = "tiger";
  p.model = &model;
  p.sample_initial = tiger::UniformTiger{};
  p.depth = 2;
  p.obs_samples = 10;
  p.particles = 30;
  p.max_iterations = 200;
  p.max_steps = 20;
  return run_suite_problem(p, o);
}

}  // namespace sextant::cli
