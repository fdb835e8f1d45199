// RockSample(7, 8) and RockSample(11, 11) for `sextant plan` and `sextant run`
// (apps/rocksample, docs/rocksample.md), on the planner capacities of
// rocksample::RockSampleProfile. The robot's belief is exact at the start:
// one particle per rock configuration, equally weighted (the planners draw
// their N particles from it).
#include <cstdint>
#include <string>

#include "cli_common.hpp"
#include "model_pil.hpp"
#include "model_run.hpp"
#include "plan_session.hpp"
#include "problems.hpp"
#include "sextant/rocksample/firmware_profiles.hpp"
#include "sextant/rocksample/rocksample_model.hpp"
#include "sextant/rocksample/rocksample_profile.hpp"
#include "sextant/rocksample/tour_family.hpp"
#include "suite_runner.hpp"

namespace sextant::cli {
namespace {

using rocksample::RockSampleProfile;
using rocksample::RockSampleToursProfile;

void refuse_inputs(const ProblemInput& input, const char* name) {
  if (!input.pomdp.empty() || !input.scenario.empty()) {
    throw UsageError(std::string("--problem ") + name +
                     ": takes no --scenario or --pomdp (the standard map is fixed; see apps/rocksample)");
  }
}

template <typename Profile = RockSampleProfile, typename Model>
int plan_on(const Model& model, const ProblemInput& input, const char* name, const SparseCliOptions& o) {
  refuse_inputs(input, name);
  constexpr std::uint32_t kConfigs = 1u << Model::kRocks;
  static_assert(kConfigs <= Profile::kMaxParticles);
  static sparse::ParticleBelief<rocksample::State, Profile::kMaxParticles> root;
  (void)root.assign_drawn(kConfigs, [&](std::size_t i) { return model.start(static_cast<std::uint16_t>(i)); });
  return plan_session<Model, Profile>(model, root, o);
}

// The true rocks of a mission: a pure function of the seed, so that every
// planner meets the same rocks on the same seed (paired comparisons).
inline constexpr std::uint64_t kTrueRocksKey = 0x50C45A3B1Eull;

template <typename Model>
rocksample::State true_start(const Model& model, std::uint64_t seed) {
  constexpr std::uint32_t kConfigs = 1u << Model::kRocks;
  const RandomStream truth_stream(seed, kTrueRocksKey, Purpose::world);
  return model.start(static_cast<std::uint16_t>(truth_stream.below(0, kConfigs)));
}

template <typename Profile = RockSampleProfile, typename Model>
int run_on(const Model& model, const ProblemInput& input, const char* name, const SparseCliOptions& o, int steps) {
  refuse_inputs(input, name);
  constexpr std::uint32_t kConfigs = 1u << Model::kRocks;
  const rocksample::State truth = true_start(model, o.seed);
  // Particle i of b0 is configuration i: the filter starts exact.
  const auto configuration = [&model](const RandomStream&, std::uint32_t i) { return model.configuration(i); };
  return run_model_mission<Model, decltype(configuration), Profile>(name, model, configuration, truth, o, steps,
                                                                    static_cast<int>(kConfigs));
}

// The leaf value h: the hindsight value (admissible) or always-east's (a
// rollout lower bound); apps/rocksample/include/sextant/rocksample/rocksample_model.hpp.
const rocksample::RockSample78& model78(rocksample::Frontier frontier) {
  static const rocksample::RockSample78 hindsight(rocksample::kMap78, rocksample::Frontier::hindsight);
  static const rocksample::RockSample78 east(rocksample::kMap78, rocksample::Frontier::east);
  return frontier == rocksample::Frontier::east ? east : hindsight;
}
const rocksample::RockSample1111& model1111(rocksample::Frontier frontier) {
  static const rocksample::RockSample1111 hindsight(rocksample::kMap1111, rocksample::Frontier::hindsight);
  static const rocksample::RockSample1111 east(rocksample::kMap1111, rocksample::Frontier::east);
  return frontier == rocksample::Frontier::east ? east : hindsight;
}
// Always-east's h, and the family of tours the leaf may hand over to
// (apps/rocksample/include/sextant/rocksample/tour_family.hpp).
const rocksample::RockSample78Tours& tours78() {
  static const rocksample::RockSample78Tours model(rocksample::kMap78);
  return model;
}
const rocksample::RockSample1111Tours& tours1111() {
  static const rocksample::RockSample1111Tours model(rocksample::kMap1111);
  return model;
}
constexpr auto kHindsight = rocksample::Frontier::hindsight;
constexpr auto kEast = rocksample::Frontier::east;

}  // namespace

int plan_rocksample(const ProblemInput& input, const SparseCliOptions& o) {
  return plan_on(model78(kHindsight), input, "rocksample", o);
}
int plan_rocksample11(const ProblemInput& input, const SparseCliOptions& o) {
  return plan_on(model1111(kHindsight), input, "rocksample11", o);
}
int run_rocksample(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  return run_on(model78(kHindsight), input, "rocksample", o, steps);
}
int run_rocksample11(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  return run_on(model1111(kHindsight), input, "rocksample11", o, steps);
}
int plan_rocksample_east(const ProblemInput& input, const SparseCliOptions& o) {
  return plan_on(model78(kEast), input, "rocksample-east", o);
}
int plan_rocksample11_east(const ProblemInput& input, const SparseCliOptions& o) {
  return plan_on(model1111(kEast), input, "rocksample11-east", o);
}
int run_rocksample_east(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  return run_on(model78(kEast), input, "rocksample-east", o, steps);
}
int run_rocksample11_east(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  return run_on(model1111(kEast), input, "rocksample11-east", o, steps);
}

namespace {

// RockSample(7, 8) in the suite: the true rocks drawn per episode, the
// robot's belief exact (one particle per configuration), as in `run`.
template <typename Model>
SuiteProblem<Model> suite_problem(const Model& model) {
  constexpr std::uint32_t kConfigs = 1u << Model::kRocks;
  SuiteProblem<Model> p;
  p.name = "rocksample";
  p.model = &model;
  p.sample_initial = [&model](const RandomStream& stream, std::uint32_t i) {
    return model.start(static_cast<std::uint16_t>(stream.below(i, kConfigs)));
  };
  p.given_belief = {static_cast<int>(kConfigs), [&model](std::uint32_t i) { return model.configuration(i); }};
  p.done = [&model](const rocksample::State& x) { return model.terminal(x); };
  p.particles = 100;
  p.max_iterations = 200;
  p.max_steps = 100;  // the good episodes exit after 15 to 35 steps
  return p;
}

}  // namespace

// The baselines and the tree planners with always-east's leaf value (d = 2,
// C = 4, the setting of docs/rocksample.md's first table), then the tree
// planners with the tours at the leaves (rows "...+t"), at d = 1, C = 4000
// and N = 256 (the exact belief): with the tours a deeper tree gains nothing,
// and many observation samples make a check's value exact enough to rank it
// against a move (the leaf memo computes at most two leaves per check,
// whatever C).
std::vector<SuiteRow> suite_rocksample(const SuiteOptions& o) {
  SuiteProblem<rocksample::RockSample78> east = suite_problem(model78(kEast));
  east.depth = 2;
  east.obs_samples = 4;
  std::vector<SuiteRow> rows = run_suite_problem<rocksample::RockSample78, RockSampleProfile>(east, o);
  SuiteProblem<rocksample::RockSample78Tours> tours = suite_problem(tours78());
  tours.planner_suffix = "+t";
  tours.only_planners = {"adaptive", "full", "focused"};
  tours.depth = 1;
  tours.obs_samples = 4000;
  tours.particles = static_cast<int>(1u << rocksample::RockSample78Tours::kRocks);
  const std::vector<SuiteRow> more = run_suite_problem<rocksample::RockSample78Tours, RockSampleToursProfile>(tours, o);
  rows.insert(rows.end(), more.begin(), more.end());
  return rows;
}

int plan_rocksample_tours(const ProblemInput& input, const SparseCliOptions& o) {
  return plan_on<RockSampleToursProfile>(tours78(), input, "rocksample-tours", o);
}
int plan_rocksample11_tours(const ProblemInput& input, const SparseCliOptions& o) {
  return plan_on<RockSampleToursProfile>(tours1111(), input, "rocksample11-tours", o);
}
int run_rocksample_tours(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  return run_on<RockSampleToursProfile>(tours78(), input, "rocksample-tours", o, steps);
}
// `run --problem rocksample-tours --profile mcu`: what the rocksample image
// runs (rocksample::McuFirmware), in process, on the same true rocks.
int run_rocksample_tours_mcu(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  refuse_inputs(input, "rocksample-tours");
  static const rocksample::RockSample78ToursOnMap model;
  return run_firmware_profile<rocksample::McuFirmware>("rocksample-tours", model, rocksample::ConfigurationDraw78{},
                                                       true_start(model, o.seed), o, steps);
}

// `pil --problem rocksample-tours`: the rocksample image behind the link,
// the model's world on the host.
int pil_rocksample_tours(const ProblemInput& input, const PilOptions& o) {
  refuse_inputs(input, "rocksample-tours");
  static const rocksample::RockSample78ToursOnMap model;
  return pil_model_mission<rocksample::McuFirmware>("rocksample-tours", "rocksample", model, true_start(model, o.seed),
                                                    o);
}
int run_rocksample11_tours(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  return run_on<RockSampleToursProfile>(tours1111(), input, "rocksample11-tours", o, steps);
}

}  // namespace sextant::cli
