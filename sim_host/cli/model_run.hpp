#pragma once
// `sextant run` for a problem without a simulator of its own: the firmware's
// mission loop (firmware/mission_loop.hpp) with the plain model adapter, on a
// board whose world is the model (firmware/model_world.hpp). The same code a
// firmware image runs; only the board is simulated. One line per step on
// stderr, the summary (or JSON) on stdout.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "cli_common.hpp"
#include "io/cpu_clock.hpp"
#include "plan_session.hpp"
#include "planning/planner_threads.hpp"
#include "planning/sparse_planners.hpp"
#include "sextant/firmware/mission_loop.hpp"
#include "sextant/firmware/model_adapter.hpp"
#include "sextant/firmware/model_world.hpp"
#include "sextant/firmware/profile.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sparse_cli.hpp"

namespace sextant::cli {

// P: the planner's capacities (the default profile unless the problem has
// its own), FilterCapacity the filter's (P's particles unless a firmware
// profile gives its filter more); filter_particles: the filter's size, 0 for
// --particles. `fixed`: the whole mission's settings instead of the planner
// flags and filter_particles (`--profile mcu`: a firmware profile's config(),
// with o.planner naming its planner). A model with terminal(x) ends the
// mission when the true state is terminal (nothing is left to earn there).
template <model::GenerativeModel Model, typename InitialState, typename P = Profile,
          std::size_t FilterCapacity = P::kMaxParticles>
int run_model_mission(const std::string& problem, const Model& model, InitialState initial,
                      const typename Model::State& truth, const SparseCliOptions& o, int steps,
                      int filter_particles = 0, const firmware::MissionConfig* fixed = nullptr) {
  if (o.deadline_ms > 0.0) {
    throw UsageError("--deadline-ms: the " + problem +
                     " mission runs on simulated time (its board's clock stands "
                     "still while planning); the iteration budget bounds each cycle");
  }
  const sparse::PlannerKind kind = chosen_planner(o.planner);
  using Adapter = firmware::ModelAdapter<Model, InitialState>;
  firmware::MissionConfig config;
  config.planner = to_params(o);
  config.filter_particles = filter_particles > 0 ? filter_particles : o.particles;
  if (fixed != nullptr) config = *fixed;

  std::vector<int> actions;
  double total = 0.0, discounted = 0.0, discount = 1.0, planning_s = 0.0;
  std::size_t memory = 0;
  std::uint32_t holds = 0, rejected = 0;
  bool started = true;
  planning::PlannerThreads threads(thread_count(o));
  sparse::with_planner<Model, P>(kind, [&]<typename Planner>() {
    using Loop = firmware::MissionLoop<Adapter, Planner, FilterCapacity>;
    Adapter adapter(model, initial);
    firmware::ModelWorldBoard<Model> board(model, truth, o.seed);
    board.set_log_sink([](hal::LogLevel, const char* line) { std::fprintf(stderr, "  firmware: %s\n", line); });
    auto planner = std::make_unique<Planner>();
    auto loop = std::make_unique<Loop>(adapter, config, *planner, board.hal());
    planning::PlannerWorkers<Planner> workers(threads);
    loop->use_workers(workers.get());
    memory = sizeof(Planner) + sizeof(Loop);
    if (loop->start(o.seed) != Status::ok) {
      started = false;
      return;
    }
    for (int k = 0; k < steps; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      const firmware::CycleReport r = loop->cycle();
      const double cycle_s = io::seconds_since(t0);
      planning_s += cycle_s;
      const auto w = board.advance();
      actions.push_back(w.acted ? w.action : -1);
      total += w.reward;
      discounted += discount * w.reward;
      discount *= model.discount();
      std::fprintf(stderr, "step %d/%d: %s %d, reward %.3f, cycle %.3f s (%s, %d iterations)\n", k + 1, steps,
                   w.acted ? "action" : "held", w.action, w.reward, cycle_s, hal::to_string(r.mode),
                   r.planned ? loop->last_plan().iterations : 0);
      if constexpr (requires { model.terminal(w.truth); }) {
        if (model.terminal(w.truth)) break;
      }
    }
    holds = board.holds();
    rejected = loop->gate_counts().rejected();
  });
  if (!started) throw UsageError("--particles: the filter holds 1 to " + std::to_string(FilterCapacity));
  if (o.json) {
    nlohmann::json j;
    j["problem"] = problem;
    j["planner"] = o.planner;
    j["steps"] = static_cast<int>(actions.size());
    j["actions"] = actions;
    j["total_reward"] = total;
    j["discounted_return"] = discounted;
    j["planning_time_s"] = planning_s;
    j["holds"] = holds;
    j["readings_rejected"] = rejected;
    j["memory_bytes"] = memory;
    j["threads"] = threads.threads();
    print_json(j);
  } else {
    std::printf("%s: %zu steps; total reward %.3f (discounted %.3f); planning time %.3f s (%s planner, %zu bytes)\n",
                problem.c_str(), actions.size(), total, discounted, planning_s, o.planner.c_str(), memory);
  }
  return kExitOk;
}

// The planner a firmware profile runs, by its --planner name.
template <firmware::FirmwareProfile Firmware>
constexpr const char* firmware_planner_name() {
  using Model = typename Firmware::Adapter::Model;
  return std::is_same_v<typename Firmware::Planner, sparse::AdaptiveSparsePlanner<Model, typename Firmware::Profile>>
             ? "adaptive"
             : "full";
}

// `run --problem P --profile mcu` for a problem whose images run the generic
// model adapter: what the image runs (Firmware's planner, capacities and
// settings), in process, from the true start `truth`; the planner flags do
// not apply. The same seed gives the actions of `sextant pil --problem P`.
template <firmware::FirmwareProfile Firmware, typename InitialState>
int run_firmware_profile(const std::string& problem, const typename Firmware::Adapter::Model& model,
                         InitialState initial, const typename Firmware::Adapter::Model::State& truth,
                         const SparseCliOptions& o, int steps) {
  using Model = typename Firmware::Adapter::Model;
  SparseCliOptions image = o;
  image.planner = firmware_planner_name<Firmware>();
  static constexpr firmware::MissionConfig kConfig = Firmware::config();
  return run_model_mission<Model, InitialState, typename Firmware::Profile, Firmware::kMaxFilterParticles>(
      problem, model, initial, truth, image, steps, 0, &kConfig);
}

}  // namespace sextant::cli
