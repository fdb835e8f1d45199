#pragma once
// One planning session of `sextant plan` for any model: the planner the
// options name, allocated before planning, run under the host deadline with
// the heap counted, and its result printed (JSON or text).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

#include "cli_common.hpp"
#include "heap_counter.hpp"
#include "planning/planner_threads.hpp"
#include "planning/sparse_planners.hpp"
#include "sparse_cli.hpp"

namespace sextant::cli {

// The planner `name` names; UsageError for an unknown name.
inline sparse::PlannerKind chosen_planner(const std::string& name) {
  const auto kind = sparse::find_planner(name);
  if (!kind) throw UsageError("--planner: expected one of " + planning::sparse_planner_list() + ", got '" + name + "'");
  return *kind;
}

// P: the planner's capacities (the default profile unless the problem has its own).
template <typename Model, typename P = Profile>
int plan_session(const Model& model, const sparse::ParticleBelief<typename Model::State, P::kMaxParticles>& root,
                 const SparseCliOptions& o) {
  const sparse::SparseParams params = to_params(o);
  const sparse::PlannerKind kind = chosen_planner(o.planner);
  sparse::SparseResult<P::kMaxActions> result;
  std::size_t memory = 0, heap = 0;
  std::vector<sparse::IterationRecord<P::kMaxActions>> iterations;
  IterationClock clock;
  double time_s = 0.0;
  nlohmann::json focused;  // the focused planner's counts
  planning::PlannerThreads threads(thread_count(o));
  sparse::with_planner<Model, P>(kind, [&]<typename Planner>() {
    auto planner = std::make_unique<Planner>();
    planning::PlannerWorkers<Planner> workers(threads);
    memory = sizeof(*planner);
    clock.times.reserve(P::kMaxIterations + 1);
    const SteadyDeadline deadline(o.deadline_ms);
    clock.start = std::chrono::steady_clock::now();
    {
      HeapCount count;
      if constexpr (!sparse::WorkersOf<Planner>::kHas) {
        result = planner->plan(model, root, params, deadline);
      } else if constexpr (requires { planner->iterations(); }) {
        result = planner->plan(model, root, params, deadline, clock.observer(), workers.get());
      } else {
        result = planner->plan(model, root, params, deadline, workers.get());
      }
      heap = count.allocations();
    }
    time_s = clock.elapsed();
    if constexpr (requires { planner->stats(); }) {
      const sparse::FocusedStats& st = planner->stats();
      focused = {{"nodes_expanded", st.expanded_nodes},
                 {"exact_leaf_nodes", st.exact_leaf_nodes},
                 {"bounded_leaf_nodes", st.bounded_leaf_nodes},
                 {"opened_posteriors", st.opened_posteriors},
                 {"trials", st.trials},
                 {"raising_trials", st.raising_trials}};
    }
    if constexpr (requires { planner->iterations(); }) {
      iterations.assign(planner->iterations().begin(), planner->iterations().end());
    }
  });
  if (result.status == Status::invalid_argument) {
    std::fprintf(stderr, "sextant plan: the parameters do not fit the planner (e.g. more actions than %d)\n",
                 P::kMaxActions);
    return kExitUsage;
  }
  if (o.json) {
    nlohmann::json j = result_json_for<P::kMaxActions>(o.planner, result, iterations, clock.times, time_s, params);
    j["memory_bytes"] = memory;
    j["heap_allocations"] = heap;
    for (const auto& [key, value] : focused.items()) j[key] = value;
    j["threads"] = threads.threads();
    print_json(j);
  } else {
    std::cout << result_text_for<P::kMaxActions>(o.planner, result, iterations, clock.times, time_s, params)
              << "planner workspace " << memory << " bytes; heap allocations during planning: " << heap << "\n";
  }
  return kExitOk;
}

}  // namespace sextant::cli
