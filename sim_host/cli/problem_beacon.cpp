// The beacon problem for `sextant plan`: the scenario's model and a root of
// N particles drawn from its initial belief.
#include "cli_common.hpp"
#include "plan_session.hpp"
#include "problems.hpp"
#include "sextant/beacon/host/scenario_file.hpp"
#include "sextant/beacon/scenario.hpp"

namespace sextant::cli {

int plan_beacon(const ProblemInput& input, const SparseCliOptions& o) {
  if (!input.pomdp.empty()) throw UsageError("--pomdp: the beacon problem reads a --scenario, not a .POMDP file");
  const beacon::host::ScenarioFile sc =
      input.scenario.empty() ? beacon::host::ScenarioFile{} : beacon::host::read_scenario(input.scenario);
  const beacon::BeaconModel model(sc.scenario.model);
  sparse::ParticleBelief<beacon::Point2, Profile::kMaxParticles> root;
  if (beacon::sample_initial_belief(sc.scenario, static_cast<std::size_t>(o.particles), o.seed, root) != Status::ok) {
    throw InputError(sc.source + ": initial_belief: expected a belief that can be sampled");
  }
  return plan_session(model, root, o);
}

}  // namespace sextant::cli
