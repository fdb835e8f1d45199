// `sextant plan`: one planning session with particle beliefs from the
// scenario's initial belief (or a Cassandra file's b0), by the full or the
// adaptive sparse-sampling planner (docs/cli.md).
#include <cstdio>
#include <iostream>

#include "cli_common.hpp"
#include "heap_counter.hpp"
#include "io/pomdp_file.hpp"
#include "io/scenario.hpp"
#include "planning/tabular_setup.hpp"
#include "sextant/pomdp/sample_b0.hpp"
#include "sextant/pomdp/tabular_generative.hpp"
#include "sparse_cli.hpp"

namespace sextant::cli {
namespace {

template <typename Model>
int plan_with(const Model& model, const sparse::ParticleBelief<typename Model::State, Profile::kMaxParticles>& root,
              const SparseCliOptions& o) {
  const sparse::SparseParams params = to_params(o);
  SparseResult result;
  std::size_t memory = 0, heap = 0;
  std::vector<sparse::IterationRecord<Profile::kMaxActions>> iterations;
  IterationClock clock;
  double time_s = 0.0;
  if (o.planner == "full") {
    auto planner = std::make_unique<sparse::FullSparsePlanner<Model, Profile>>();
    memory = sizeof(*planner);
    const SteadyDeadline deadline(o.deadline_ms);
    clock.start = std::chrono::steady_clock::now();
    {
      HeapCount count;
      result = planner->plan(model, root, params, deadline);
      heap = count.allocations();
    }
    time_s = clock.elapsed();
  } else {
    auto planner = std::make_unique<sparse::AdaptiveSparsePlanner<Model, Profile>>();
    memory = sizeof(*planner);
    clock.times.reserve(Profile::kMaxIterations + 1);
    const SteadyDeadline deadline(o.deadline_ms);
    clock.start = std::chrono::steady_clock::now();
    {
      HeapCount count;
      result = planner->plan(model, root, params, deadline, clock.observer());
      heap = count.allocations();
    }
    time_s = clock.elapsed();
    iterations.assign(planner->iterations().begin(), planner->iterations().end());
  }
  if (result.status == Status::invalid_argument) {
    std::fprintf(stderr, "sextant plan: the parameters do not fit the planner (e.g. more actions than %d)\n",
                 Profile::kMaxActions);
    return kExitUsage;
  }
  if (o.json) {
    nlohmann::json j = result_json(o.planner, result, iterations, clock.times, time_s, params);
    j["memory_bytes"] = memory;
    j["heap_allocations"] = heap;
    print_json(j);
  } else {
    std::cout << result_text(o.planner, result, iterations, clock.times, time_s, params) << "planner workspace "
              << memory << " bytes; heap allocations during planning: " << heap << "\n";
  }
  return kExitOk;
}

}  // namespace

int cmd_plan(int argc, char** argv) {
  CLI::App app{"One planning session with particle beliefs (sparse sampling), from the scenario's initial belief",
               "sextant plan"};
  SparseCliOptions o;
  std::string scenario_path, pomdp_path;
  auto* scen = app.add_option("--scenario", scenario_path, "beacon scenario file (JSON); default: the built-in one");
  auto* pomdp = app.add_option("--pomdp", pomdp_path, "plan on a discrete POMDP (Cassandra .POMDP file) instead");
  scen->excludes(pomdp);
  add_planner_options(app, o, true);
  if (auto code = parse_arguments(app, argc, argv)) return *code;
  return run_guarded("sextant plan", [&]() -> int {
    if (!pomdp_path.empty()) {
      const io::PomdpTables tables = io::read_cassandra_pomdp(pomdp_path);
      const TabularPomdp view = tables.view();
      planning::TabularModelStorage storage;
      if (!storage.build(view)) {
        throw InputError(pomdp_path + ": (model): expected a valid POMDP, got one that fails validation");
      }
      // The root: N states drawn from b0.
      sparse::ParticleBelief<int, Profile::kMaxParticles> root;
      sample_root_from_b0(view, o.particles, o.seed, root);
      return plan_with(storage.model(), root, o);
    }
    const io::Scenario sc = scenario_path.empty() ? io::Scenario{} : io::read_scenario(scenario_path);
    const beacon::BeaconModel model(sc.mission.model);
    sparse::ParticleBelief<beacon::Point2, Profile::kMaxParticles> root;
    if (beacon::sample_initial_belief(sc.mission, static_cast<std::size_t>(o.particles), o.seed, root) != Status::ok) {
      throw InputError(sc.source + ": initial_belief: expected a belief that can be sampled");
    }
    return plan_with(model, root, o);
  });
}

}  // namespace sextant::cli
