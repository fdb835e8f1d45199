// The focused planner's rows of `sextant bench sparse` (docs/benchmarks.md):
// Experiment 3's first planning session and 10-step mission, against the full
// planner with the same parameters and seeds. The focused planner's bounds are
// bounds on that full planner's Q on the same samples, so every certified
// session must choose the full planner's action; the rows count it.
//
// Times are the planning thread's CPU time, medians over seeds, as in
// bench_sparse.cpp. With worker threads each first session is planned twice,
// serially and on the workers, both timed on the wall clock (CPU time of the
// calling thread does not count the workers), and the two results compared;
// a third time through a one-worker executor on the calling thread that clocks
// its batches, for the session's serial fraction.
#include "bench_focused.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "bench_stats.hpp"
#include "io/cpu_clock.hpp"
#include "planning/planner_threads.hpp"
#include "sextant/beacon/host/scenario_file.hpp"
#include "sextant/beacon/host/world.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/replanning_loop.hpp"

namespace sextant::cli {
namespace {

using io::thread_cpu_seconds;
using Focused = sparse::FocusedSparsePlanner<beacon::BeaconModel, Profile>;
using Full = sparse::FullSparsePlanner<beacon::BeaconModel, Profile>;

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Every field the thread-count equality tests compare.
bool same_session(const SparseResult& a, const sparse::FocusedStats& sa, const SparseResult& b,
                  const sparse::FocusedStats& sb) {
  bool ok = a.status == b.status && a.outcome == b.outcome && a.action == b.action && a.certified == b.certified &&
            a.iterations == b.iterations && a.original_nodes == b.original_nodes && a.stored_nodes == b.stored_nodes &&
            same_value(a.regret_bound, b.regret_bound) && sa.trials == sb.trials &&
            sa.raising_trials == sb.raising_trials && sa.expanded_nodes == sb.expanded_nodes &&
            sa.exact_leaf_nodes == sb.exact_leaf_nodes && sa.bounded_leaf_nodes == sb.bounded_leaf_nodes &&
            sa.opened_posteriors == sb.opened_posteriors;
  for (int i = 0; i < a.num_actions; ++i) ok = ok && same_value(a.ub[i], b.ub[i]) && same_value(a.lb[i], b.lb[i]);
  return ok;
}

// One worker, the calling thread: the thread CPU time spent inside batches
// (the expansions' tasks); the rest of a session is its serial part, which
// no number of workers shortens.
class BatchClock final : public Executor {
 public:
  [[nodiscard]] std::size_t workers() const override { return 1; }
  void run(TaskBatch& batch, std::size_t count) override {
    const double t0 = thread_cpu_seconds();
    serial_.run(batch, count);
    inside += thread_cpu_seconds() - t0;
  }
  double inside = 0.0;

 private:
  SerialExecutor serial_;
};

sparse::SparseParams exp3_params(std::uint64_t seed, bool leaf_expectation) {
  sparse::SparseParams p;
  p.depth = 3;
  p.obs_samples = 50;
  p.particles = 50;
  p.seed = seed;
  p.leaf_expectation = leaf_expectation;
  return p;
}

}  // namespace

void print_focused_row(const nlohmann::json& r) {
  std::fprintf(stderr,
               "  %-58s sessions %3d  focused %8.4f s (p90 %.4f)  full %8.4f s  certified %d  "
               "same action as full %d/%d (certified: %d/%d)\n",
               r["name"].get<std::string>().c_str(), r["sessions"].get<int>(), r["median_focused_s"].get<double>(),
               r["p90_focused_s"].get<double>(), r["median_full_s"].get<double>(), r["certified"].get<int>(),
               r["same_action"].get<int>(), r["checked_against_full"].get<int>(), r["certified_same_action"].get<int>(),
               r["certified_checked"].get<int>());
  std::string ends;
  for (const auto& [outcome, count] : r["outcomes"].items())
    ends += " " + outcome + ": " + std::to_string(count.get<int>());
  std::fprintf(
      stderr, "    focused outcomes:%s; median nodes expanded %.0f, posteriors opened %.0f; median regret bound %.4g\n",
      ends.c_str(), r["median_nodes_expanded"].get<double>(), r["median_opened_posteriors"].get<double>(),
      r["median_regret_bound"].get<double>());
  if (r["certified_broken"].get<int>() > 0) {
    std::fprintf(stderr, "    *** WARNING: %d certified sessions chose another action than the full planner ***\n",
                 r["certified_broken"].get<int>());
  }
  if (r.contains("median_focused_threads_wall_s")) {
    std::fprintf(stderr,
                 "    %d threads (wall clock): serial %.4f s, threads %.4f s, speed-up %.2fx; identical to serial "
                 "%d/%d; serial fraction %.4f\n",
                 r["threads"].get<int>(), r["median_focused_serial_wall_s"].get<double>(),
                 r["median_focused_threads_wall_s"].get<double>(), r["speedup_threads"].get<double>(),
                 r["identical_to_serial"].get<int>(), r["sessions"].get<int>(),
                 r["median_serial_fraction"].get<double>());
  }
  if (r.contains("missions")) {
    std::fprintf(stderr, "  missions: %d/%d reached the goal, %d collisions; median mission planning time %.3f s\n",
                 r["reached_goal"].get<int>(), r["missions"].get<int>(), r["collisions"].get<int>(),
                 r["median_mission_focused_s"].get<double>());
  }
}

nlohmann::json bench_focused(const FocusedBenchOptions& o) {
  nlohmann::json rows = nlohmann::json::array();
  const beacon::host::ScenarioFile sc;
  const beacon::BeaconModel model(sc.scenario.model);
  auto focused = std::make_unique<Focused>();
  auto full = std::make_unique<Full>();
  auto root = std::make_unique<sparse::ParticleBelief<beacon::Point2, Profile::kMaxParticles>>();

  planning::PlannerThreads threads(static_cast<std::size_t>(o.threads));
  planning::PlannerWorkers<Focused> workers(threads);
  BatchClock batch_clock;
  Focused::Workers clocked;
  auto clocked_slot = std::make_unique<Focused::Workers::Slot>();
  (void)clocked.attach(batch_clock, {clocked_slot.get(), 1});
  const NoDeadline none;

  std::fprintf(stderr, "Focused planner, Experiment 3 first planning session (d=3, C=N=50), %d seeds...\n", o.seeds);
  for (bool le : {false, true}) {
    FocusedSeries series;
    series.threads = static_cast<int>(threads.threads());
    for (int s = 1; s <= o.seeds; ++s) {
      if (!o.shard.has(s)) continue;
      (void)beacon::sample_initial_belief(sc.scenario, 50, static_cast<std::uint64_t>(s), *root);
      const sparse::SparseParams p = exp3_params(static_cast<std::uint64_t>(s), le);
      const double w0 = wall_seconds();
      double t0 = thread_cpu_seconds();
      const SparseResult r = focused->plan(model, *root, p);
      series.add(r, focused->stats(), thread_cpu_seconds() - t0, s, 0);
      if (workers.get() != nullptr) {
        const double w1 = wall_seconds();
        const sparse::FocusedStats serial_stats = focused->stats();
        const SparseResult t = focused->plan(model, *root, p, none, workers.get());
        const double threaded_s = wall_seconds() - w1;
        const bool same_result = same_session(r, serial_stats, t, focused->stats());
        batch_clock.inside = 0.0;
        const double c0 = thread_cpu_seconds();
        (void)focused->plan(model, *root, p, none, &clocked);
        const double session_s = thread_cpu_seconds() - c0;
        series.add_threads(w1 - w0, threaded_s, same_result,
                           session_s > 0 ? (session_s - batch_clock.inside) / session_s : 0.0);
      }
      if (s <= (le ? o.seeds : o.full_seeds)) {
        t0 = thread_cpu_seconds();
        const SparseResult f = full->plan(model, *root, p);
        series.check(r, f, thread_cpu_seconds() - t0);
      }
    }
    rows.push_back(series.json(le ? "exp3 first session: focused+le vs improved full"
                                  : "exp3 first session: focused vs plain full"));
    print_focused_row(rows.back());
  }

  if (o.mission_seeds > 0) {
    std::fprintf(stderr, "Focused planner, 10-step missions, %d seeds...\n", o.mission_seeds);
    for (bool le : {false, true}) {
      FocusedSeries steps;
      steps.mission_row = true;
      for (int s = 1; s <= o.mission_seeds; ++s) {
        if (!o.shard.has(s)) continue;
        sparse::ReplanningLoop<beacon::BeaconModel, Focused, Profile::kMaxParticles> mission(
            model, *focused, exp3_params(0, le), static_cast<std::uint64_t>(s));
        (void)beacon::sample_initial_belief(sc.scenario, 50, static_cast<std::uint64_t>(s), *root);
        mission.start(*root);
        beacon::host::BeaconWorld world(sc.scenario, mix64(static_cast<std::uint64_t>(s) ^ 0x3017Dull));
        beacon::Point2 reading;
        bool have = false;
        FocusedMission m;
        m.seed = s;
        for (int k = 0; k < sc.scenario.steps; ++k) {
          const double t0 = thread_cpu_seconds();
          const auto st = mission.step(have ? &reading : nullptr);
          const double t1 = thread_cpu_seconds();
          m.focused_s += t1 - t0;
          steps.add(st.plan, focused->stats(), t1 - t0, s, k + 1);
          if (s <= (le ? o.mission_seeds : o.full_mission_seeds)) {
            // The same belief and the same session seed as the loop's (replanning_loop.hpp).
            sparse::SparseParams p = exp3_params(0, le);
            p.seed = mix64(static_cast<std::uint64_t>(s) ^ mix64(static_cast<std::uint64_t>(k) + 0x5E55ull));
            const double t2 = thread_cpu_seconds();
            const SparseResult f = full->plan(model, mission.belief(), p);
            steps.check(st.plan, f, thread_cpu_seconds() - t2);
            if (f.action != st.action)
              std::fprintf(stderr, "    mission %d step %d: focused %d (%s), full %d\n", s, k + 1, st.action,
                           st.plan.certified ? "certified" : "not certified", f.action);
          }
          const beacon::host::WorldStep w = world.apply(st.action);
          if (w.collided) ++m.collisions;
          reading = w.reading;
          have = true;
          if (w.at_goal) {
            m.reached = true;
            break;
          }
        }
        steps.add_mission(m);
      }
      rows.push_back(steps.json(le ? "exp3 mission steps: focused+le vs improved full"
                                   : "exp3 mission steps: focused vs plain full"));
      print_focused_row(rows.back());
    }
  }
  return rows;
}

}  // namespace sextant::cli
