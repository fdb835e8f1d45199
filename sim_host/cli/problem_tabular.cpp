// A discrete POMDP from a Cassandra file for `sextant plan`: the tables'
// generative model (alias tables, built once before planning) and a root of
// N states drawn from b0.
#include <memory>

#include "cli_common.hpp"
#include "io/pomdp_file.hpp"
#include "model_run.hpp"
#include "plan_session.hpp"
#include "planning/tabular_setup.hpp"
#include "problems.hpp"
#include "sextant/pomdp/sample_b0.hpp"
#include "sextant/pomdp/tabular_generative.hpp"

namespace sextant::cli {

namespace {

// The file's tables and their generative model, checked against the profile.
struct LoadedTabular {
  io::PomdpTables tables;
  TabularPomdp view;
  planning::TabularModelStorage storage;
};

void load(const ProblemInput& input, LoadedTabular& out) {
  if (input.pomdp.empty()) throw UsageError("--pomdp: the tabular problem needs a Cassandra .POMDP file");
  if (!input.scenario.empty()) throw UsageError("--scenario: the tabular problem reads a --pomdp file, not a scenario");
  out.tables = io::read_cassandra_pomdp(input.pomdp);
  out.view = out.tables.view();
  if (out.view.num_actions > Profile::kMaxActions) {
    throw InputError(input.pomdp + ": actions: expected at most " + std::to_string(Profile::kMaxActions) +
                     " (the particle planners' profile), got " + std::to_string(out.view.num_actions));
  }
  if (!out.storage.build(out.view)) {
    throw InputError(input.pomdp + ": (model): expected a valid POMDP, got one that fails validation");
  }
}

}  // namespace

int plan_tabular(const ProblemInput& input, const SparseCliOptions& o) {
  auto loaded = std::make_unique<LoadedTabular>();
  load(input, *loaded);
  const TabularPomdp& view = loaded->view;
  planning::TabularModelStorage& storage = loaded->storage;
  sparse::ParticleBelief<int, Profile::kMaxParticles> root;
  sample_root_from_b0(view, o.particles, o.seed, root);
  return plan_session(storage.model(), root, o);
}

// The closed loop on the file's own dynamics: the true start is drawn from
// b0 (the world's stream of the seed), the filter's particles too.
int run_tabular(const ProblemInput& input, const SparseCliOptions& o, int steps) {
  auto loaded = std::make_unique<LoadedTabular>();
  load(input, *loaded);
  const TabularPomdp* view = &loaded->view;
  const auto from_b0 = [view](const RandomStream& stream, std::uint32_t i) {
    return b0_state(*view, stream.uniform(i));
  };
  const RandomStream world(o.seed, 0xB0ull, Purpose::world);
  return run_model_mission("tabular", loaded->storage.model(), from_b0, b0_state(*view, world.uniform(0)), o, steps);
}

}  // namespace sextant::cli
