// RockSample(7, 8) and RockSample(11, 11) for `sextant plan` and `sextant run`
// (apps/rocksample, docs/rocksample.md), on the planner capacities of
// rocksample::RockSampleProfile. The robot's belief is exact at the start:
// one particle per rock configuration, equally weighted (the planners draw
// their N particles from it).
#include <cstdint>
#include <string>

#include "cli_common.hpp"
#include "model_run.hpp"
#include "plan_session.hpp"
#include "problems.hpp"
#include "sextant/rocksample/rocksample_model.hpp"
#include "sextant/rocksample/rocksample_profile.hpp"

namespace sextant::cli {
namespace {

using rocksample::RockSampleProfile;

void refuse_inputs(const ProblemInput& input, const char* name) {
  if (!input.pomdp.empty() || !input.scenario.empty()) {
    throw UsageError(std::string("--problem ") + name +
                     ": takes no --scenario or --pomdp (the standard map is fixed; see apps/rocksample)");
  }
}

template <typename Model>
int plan_on(const Model& model, const ProblemInput& input, const char* name, const SparseCliOptions& o) {
  refuse_inputs(input, name);
  constexpr std::uint32_t kConfigs = 1u << Model::kRocks;
  static_assert(kConfigs <= RockSampleProfile::kMaxParticles);
  static sparse::ParticleBelief<rocksample::State, RockSampleProfile::kMaxParticles> root;
  (void)root.assign_drawn(kConfigs, [&](std::size_t i) { return model.start(static_cast<std::uint16_t>(i)); });
  return plan_session<Model, RockSampleProfile>(model, root, o);
}

// The true rocks of a mission: a pure function of the seed, so that every
// planner meets the same rocks on the same seed (paired comparisons).
inline constexpr std::uint64_t kTrueRocksKey = 0x50C45A3B1Eull;

template <typename Model>
int run_on(const Model& model, const ProblemInput& input, const char* name, const SparseCliOptions& o, int steps) {
  refuse_inputs(input, name);
  constexpr std::uint32_t kConfigs = 1u << Model::kRocks;
  const RandomStream truth_stream(o.seed, kTrueRocksKey, Purpose::world);
  const rocksample::State truth = model.start(static_cast<std::uint16_t>(truth_stream.below(0, kConfigs)));
  // Particle i of b0 is configuration i: the filter starts exact.
  const auto configuration = [&model](const RandomStream&, std::uint32_t i) {
    return model.start(static_cast<std::uint16_t>(i % kConfigs));
  };
  return run_model_mission<Model, decltype(configuration), RockSampleProfile>(name, model, configuration, truth, o,
                                                                              steps, static_cast<int>(kConfigs));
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

}  // namespace sextant::cli
