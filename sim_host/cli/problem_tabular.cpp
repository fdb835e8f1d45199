// A discrete POMDP from a Cassandra file for `sextant plan`: the tables'
// generative model (alias tables, built once before planning) and a root of
// N states drawn from b0.
#include "cli_common.hpp"
#include "io/pomdp_file.hpp"
#include "plan_session.hpp"
#include "planning/tabular_setup.hpp"
#include "problems.hpp"
#include "sextant/pomdp/sample_b0.hpp"
#include "sextant/pomdp/tabular_generative.hpp"

namespace sextant::cli {

int plan_tabular(const ProblemInput& input, const SparseCliOptions& o) {
  if (input.pomdp.empty()) throw UsageError("--pomdp: the tabular problem needs a Cassandra .POMDP file");
  if (!input.scenario.empty()) throw UsageError("--scenario: the tabular problem reads a --pomdp file, not a scenario");
  const io::PomdpTables tables = io::read_cassandra_pomdp(input.pomdp);
  const TabularPomdp view = tables.view();
  if (view.num_actions > Profile::kMaxActions) {
    throw InputError(input.pomdp + ": actions: expected at most " + std::to_string(Profile::kMaxActions) +
                     " (the particle planners' profile), got " + std::to_string(view.num_actions));
  }
  planning::TabularModelStorage storage;
  if (!storage.build(view)) {
    throw InputError(input.pomdp + ": (model): expected a valid POMDP, got one that fails validation");
  }
  sparse::ParticleBelief<int, Profile::kMaxParticles> root;
  sample_root_from_b0(view, o.particles, o.seed, root);
  return plan_session(storage.model(), root, o);
}

}  // namespace sextant::cli
