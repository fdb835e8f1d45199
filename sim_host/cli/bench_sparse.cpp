// `sextant bench sparse`: full vs adaptive sparse sampling in one process
// (docs/benchmarks.md). Experiment 2: random tabular POMDPs (|X| = 1000,
// |Z| = 2000, |A| = 2; d = 3, K = N = 50 and 90 by default). Experiment 3:
// the beacon mission's first planning session (d = 3, C = N = 50) over many
// seeds, and the 10-step mission, where at every step the full planner plans
// from the same belief as the adaptive one (action agreement per session).
// The focused planner's rows (bench_focused.cpp for Experiment 3, here for
// Experiment 2) plan with the full planner's parameters and check its action.
//
// Times are the planning thread's CPU time (the machine is shared; wall
// time under load says little), medians over seeds. "plain full" samples the
// deepest level like the paper; "improved full" uses --leaf-expectation (the
// weighted mean reward of the propagated particles at the deepest level),
// and is compared with the adaptive planner using the same shortcut.
#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "bench_focused.hpp"
#include "bench_stats.hpp"

#include "bench_series.hpp"
#include "bench_shard.hpp"
#include "cli_common.hpp"
#include "io/cpu_clock.hpp"
#include "io/random_pomdp.hpp"
#include "kernel_costs.hpp"
#include "planning/tabular_setup.hpp"
#include "sextant/beacon/host/scenario_file.hpp"
#include "sextant/beacon/host/world.hpp"
#include "sextant/pomdp/sample_b0.hpp"
#include "sextant/pomdp/tabular_generative.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sextant/sparse/replanning_loop.hpp"
#include "sextant/threads/thread_pool.hpp"
#include "sparse_cli.hpp"

namespace sextant::cli {
namespace {

using io::thread_cpu_seconds;

}  // namespace

void print_row(const nlohmann::json& r) {
  std::fprintf(stderr,
               "  %-62s sessions %3d  full %8.4f s  adaptive %8.4f s  ratio %6.2f  same action %d/%d  certified %d\n",
               r["name"].get<std::string>().c_str(), r["sessions"].get<int>(), r["median_full_s"].get<double>(),
               r["median_adaptive_s"].get<double>(), r["ratio"].get<double>(), r["same_action"].get<int>(),
               r["sessions"].get<int>(), r["certified"].get<int>());
  std::string ends;
  for (const auto& [outcome, count] : r["outcomes"].items())
    ends += " " + outcome + ": " + std::to_string(count.get<int>());
  std::fprintf(stderr, "    adaptive outcomes:%s; median regret bound %.4g\n", ends.c_str(),
               r["median_regret_bound"].get<double>());
}

void print_mission_summary(const nlohmann::json& r) {
  std::fprintf(stderr,
               "  missions: %d/%d reached the goal, %d collisions; median mission planning time full %.3f s, "
               "adaptive %.3f s\n",
               r["reached_goal"].get<int>(), r["missions"].get<int>(), r["collisions"].get<int>(),
               r["median_mission_full_s"].get<double>(), r["median_mission_adaptive_s"].get<double>());
}

namespace {

// The adaptive configurations the tables compare: the paper's experiments,
// this project's defaults (SparseParams), and those with the blind lb rule.
struct AdaptiveConfig {
  const char* name;
  sparse::Strategy strategy;
  double initial_original_fraction;
  int initial_original_depth;
  sparse::LbRule lb_rule;
};
constexpr AdaptiveConfig kPaperConfig{"paper: random, 15% original", sparse::Strategy::random,
                                      kPaperInitialOriginalFraction, 0, sparse::LbRule::certified};
constexpr AdaptiveConfig kOurConfig{"ours: gap, root original", sparse::Strategy::gap, 0.0, 1,
                                    sparse::LbRule::certified};
constexpr AdaptiveConfig kOurBlindConfig{"ours, lb rule blind", sparse::Strategy::gap, 0.0, 1, sparse::LbRule::blind};

sparse::SparseParams with_config(sparse::SparseParams p, const AdaptiveConfig& c) {
  p.strategy = c.strategy;
  p.initial_original_fraction = c.initial_original_fraction;
  p.initial_original_depth = c.initial_original_depth;
  p.lb_rule = c.lb_rule;
  return p;
}

template <typename Planner, typename Model, typename Belief>
SparseResult timed_plan(Planner& planner, const Model& model, const Belief& root, const sparse::SparseParams& p,
                        double& seconds) {
  const double t0 = thread_cpu_seconds();
  const SparseResult r = planner.plan(model, root, p);
  seconds = thread_cpu_seconds() - t0;
  return r;
}

// The adaptive planner under each (params, series) pair, against the full
// planner's session f (tf seconds) on the same belief.
template <typename Model, typename Belief>
void compare_adaptive(int seed, const SparseResult& f, double tf, const Model& model, const Belief& root,
                      std::initializer_list<std::pair<sparse::SparseParams, Series*>> adaptive_runs,
                      sparse::AdaptiveSparsePlanner<Model, Profile>& adaptive) {
  for (const auto& [params, series] : adaptive_runs) {
    double ta = 0.0;
    const SparseResult a = timed_plan(adaptive, model, root, params, ta);
    series->add({seed, 0, tf, ta, f.action == a.action, a.certified, sparse::to_string(a.outcome), a.regret_bound});
  }
}

// The deepest level's kernels in isolation (kernel_costs.hpp), printed before
// the sessions: what any session pays 2 million (Gaussian steps) and 8
// million (rewards) times at d = 3, C = N = 50, |A| = 4.
nlohmann::json kernel_costs(const beacon::BeaconModel& model) {
  constexpr int kRepeats = 7;
  const KernelCosts k = measure_kernel_costs(model, kRepeats);
  std::fprintf(stderr,
               "Kernels (ns per call, best of %d): Philox4x32-10 block %.2f, Gaussian step (block + 2 ziggurat draws) "
               "%.2f one at a time, %.2f in batches of 50; beacon reward (batches of 50) %.2f "
               "(sextant bench kernels sets them against this core's limits)\n",
               kRepeats, k.philox_block_ns, k.gaussian_step_ns, k.gaussian_step_batched_ns, k.beacon_reward_ns);
  return {{"philox_block_ns", k.philox_block_ns},
          {"gaussian_step_ns", k.gaussian_step_ns},
          {"gaussian_step_batched_ns", k.gaussian_step_batched_ns},
          {"beacon_reward_ns", k.beacon_reward_ns}};
}

}  // namespace

int bench_sparse(int argc, char** argv) {
  CLI::App app{"Full vs adaptive sparse sampling: the paper's Experiments 2 and 3", "sextant bench sparse"};
  int seeds = 50, plain_seeds = 5, mission_seeds = 20, exp2_seeds = 5;
  std::vector<int> exp2_sizes{50, 90};  // K = N (the paper's)
  bool json = false, skip_exp2 = false, skip_mission = false, skip_focused = false, only_focused = false;
  FocusedBenchOptions focused;
  Shard shard;
  app.add_option("--seeds", seeds, "Experiment 3 first planning sessions")->check(CLI::Range(1, 10000));
  app.add_option("--plain-full-seeds", plain_seeds, "of those, how many also run the plain full planner (slow)")
      ->check(CLI::Range(0, 10000));
  app.add_option("--mission-seeds", mission_seeds, "Experiment 3 10-step missions")->check(CLI::Range(0, 10000));
  app.add_option("--exp2-seeds", exp2_seeds, "Experiment 2 random POMDPs per (K, N)")->check(CLI::Range(0, 1000));
  constexpr int kMaxExp2Size = std::min(Profile::kMaxObsSamples, static_cast<int>(Profile::kMaxParticles));
  app.add_option("--exp2-sizes", exp2_sizes,
                 "Experiment 2's K = N values, each in [1, " + std::to_string(kMaxExp2Size) + "] (default 50,90)")
      ->check(CLI::Range(1, kMaxExp2Size))
      ->delimiter(',');
  app.add_flag("--skip-exp2", skip_exp2, "skip Experiment 2 (its adaptive and focused rows)");
  app.add_flag("--skip-mission", skip_mission, "skip the missions");
  app.add_flag("--skip-focused", skip_focused, "skip the focused planner's rows (Experiments 2 and 3)");
  app.add_flag("--only-focused", only_focused,
               "run only the focused planner's rows: Experiment 3's, and Experiment 2's (the full planner still "
               "plans those problems, to check them; --skip-exp2 leaves them out)");
  app.add_option("--focused-full-seeds", focused.full_seeds,
                 "of the first sessions, how many the plain full planner checks the focused one on (slow)")
      ->check(CLI::Range(0, 10000));
  app.add_option("--focused-full-mission-seeds", focused.full_mission_seeds,
                 "of the missions, how many the plain full planner replans at every step (slow)")
      ->check(CLI::Range(0, 10000));
  app.add_option("--threads", focused.threads,
                 "also plan each of the focused planner's first sessions on this many worker threads, in [1, " +
                     std::to_string(threads::ThreadPool::kMaxWorkers) +
                     "], and compare it with the serial session (wall clock; default 1: serial only)")
      ->check(CLI::Range(1, static_cast<int>(threads::ThreadPool::kMaxWorkers)));
  add_shard_option(app, shard);
  app.add_flag("--json", json, "print one JSON object on stdout");
  if (auto code = parse_arguments(app, argc, argv)) return *code;
  return run_guarded("sextant bench sparse", [&]() -> int {
    nlohmann::json rows = nlohmann::json::array();
    nlohmann::json kernels;
    const auto label = [](const char* what, const AdaptiveConfig& c) {
      return std::string(what) + " (" + c.name + ")";
    };

    // --- Experiment 3: first planning session -----------------------------
    if (!only_focused) {
      const beacon::host::ScenarioFile sc;
      const beacon::BeaconModel model(sc.scenario.model);
      // Allocated (and zeroed) once, as on the robot: sessions reuse the workspace.
      auto full = std::make_unique<sparse::FullSparsePlanner<beacon::BeaconModel, Profile>>();
      auto adaptive = std::make_unique<sparse::AdaptiveSparsePlanner<beacon::BeaconModel, Profile>>();
      auto root = std::make_unique<sparse::ParticleBelief<beacon::Point2, Profile::kMaxParticles>>();
      kernels = kernel_costs(model);
      Series plain_paper, plain_ours, improved_paper, improved_ours, improved_ours_le, improved_blind;
      std::fprintf(stderr, "Experiment 3, first planning session (d=3, C=N=50), %d seeds...\n", seeds);
      for (int s = 1; s <= seeds; ++s) {
        if (!shard.has(s)) continue;
        (void)beacon::sample_initial_belief(sc.scenario, 50, static_cast<std::uint64_t>(s), *root);
        sparse::SparseParams p;
        p.depth = 3;
        p.obs_samples = 50;
        p.particles = 50;
        p.seed = static_cast<std::uint64_t>(s);
        sparse::SparseParams le = p;
        le.leaf_expectation = true;
        const sparse::SparseParams paper = with_config(p, kPaperConfig), ours = with_config(p, kOurConfig);
        double tf = 0.0;
        if (s <= plain_seeds) {
          const SparseResult f = timed_plan(*full, model, *root, p, tf);
          compare_adaptive(s, f, tf, model, *root, {{paper, &plain_paper}, {ours, &plain_ours}}, *adaptive);
        }
        const SparseResult f = timed_plan(*full, model, *root, le, tf);
        compare_adaptive(s, f, tf, model, *root,
                         {{paper, &improved_paper},
                          {ours, &improved_ours},
                          {with_config(le, kOurConfig), &improved_ours_le},
                          {with_config(p, kOurBlindConfig), &improved_blind}},
                         *adaptive);
      }
      rows.push_back(plain_paper.json(label("exp3 first session: plain full vs adaptive", kPaperConfig)));
      rows.push_back(plain_ours.json(label("exp3 first session: plain full vs adaptive", kOurConfig)));
      rows.push_back(improved_paper.json(label("exp3 first session: improved full vs adaptive", kPaperConfig)));
      rows.push_back(improved_ours.json(label("exp3 first session: improved full vs adaptive", kOurConfig)));
      rows.push_back(improved_ours_le.json(label("exp3 first session: improved full vs adaptive+le", kOurConfig)));
      rows.push_back(improved_blind.json(label("exp3 first session: improved full vs adaptive", kOurBlindConfig)));
      for (std::size_t i = rows.size() - 6; i < rows.size(); ++i) print_row(rows[i]);

      // --- Experiment 3: 10-step missions (adaptive drives; full replans the same belief)
      if (!skip_mission && mission_seeds > 0) {
        std::fprintf(stderr, "Experiment 3, 10-step missions, %d seeds...\n", mission_seeds);
        Series steps;
        std::vector<BenchMission> missions;
        for (int s = 1; s <= mission_seeds; ++s) {
          if (!shard.has(s)) continue;
          BenchMission m;
          m.seed = s;
          sparse::SparseParams p;
          p.depth = 3;
          p.obs_samples = 50;
          p.particles = 50;
          p = with_config(p, kOurConfig);
          sparse::SparseParams improved = p;
          improved.leaf_expectation = true;
          using Adaptive = sparse::AdaptiveSparsePlanner<beacon::BeaconModel, Profile>;
          sparse::ReplanningLoop<beacon::BeaconModel, Adaptive, Profile::kMaxParticles> mission(
              model, *adaptive, p, static_cast<std::uint64_t>(s));
          (void)beacon::sample_initial_belief(sc.scenario, 50, static_cast<std::uint64_t>(s), *root);
          mission.start(*root);
          beacon::host::BeaconWorld world(sc.scenario, mix64(static_cast<std::uint64_t>(s) ^ 0x3017Dull));
          double total_full = 0.0, total_adaptive = 0.0;
          beacon::Point2 reading;
          bool have = false;
          for (int k = 0; k < sc.scenario.steps; ++k) {
            const double t0 = thread_cpu_seconds();
            const auto st = mission.step(have ? &reading : nullptr);
            const double t1 = thread_cpu_seconds();
            improved.seed = mix64(static_cast<std::uint64_t>(s) ^ mix64(static_cast<std::uint64_t>(k) + 0x5E55ull));
            const SparseResult f = full->plan(model, mission.belief(), improved);
            const double t2 = thread_cpu_seconds();
            total_adaptive += t1 - t0;
            total_full += t2 - t1;
            steps.add({s, k, t2 - t1, t1 - t0, f.action == st.action, st.plan.certified,
                       sparse::to_string(st.plan.outcome), st.plan.regret_bound});
            const beacon::host::WorldStep w = world.apply(st.action);
            if (w.collided) ++m.collisions;
            reading = w.reading;
            have = true;
            if (w.at_goal) {
              m.reached = true;
              break;
            }
          }
          m.full_s = total_full;
          m.adaptive_s = total_adaptive;
          missions.push_back(m);
        }
        rows.push_back(
            mission_row_json(steps, missions, label("exp3 mission steps: improved full vs adaptive", kOurConfig)));
        print_row(rows.back());
        print_mission_summary(rows.back());
      }
    }

    // --- The focused planner on Experiment 3 -----------------------------------
    if (!skip_focused) {
      focused.seeds = seeds;
      focused.full_seeds = std::min(focused.full_seeds, seeds);
      focused.mission_seeds = skip_mission ? 0 : mission_seeds;
      focused.full_mission_seeds = std::min(focused.full_mission_seeds, focused.mission_seeds);
      focused.shard = shard;
      for (auto& row : bench_focused(focused)) rows.push_back(row);
    }

    // --- Experiment 2: random tabular POMDPs ---------------------------------
    // The full planner plans every problem: the adaptive rows are timed against
    // it, and the focused rows check their certificates against its action.
    const bool exp2_adaptive = !only_focused, exp2_focused = !skip_focused;
    if (!skip_exp2 && exp2_seeds > 0 && (exp2_adaptive || exp2_focused)) {
      // No leaf policies in the tabular model, so the focused planner accepts it.
      using TabularFocused = sparse::FocusedSparsePlanner<TabularGenerative, Profile>;
      auto focused_planner = std::make_unique<TabularFocused>();
      for (const int size : exp2_sizes) {
        Series paper_series, our_series, blind_series;
        FocusedSeries focused_series;
        std::fprintf(stderr, "Experiment 2 (|X|=1000, |Z|=2000, |A|=2, d=3, K=N=%d), %d problems...\n", size,
                     exp2_seeds);
        for (int s = 1; s <= exp2_seeds; ++s) {
          if (!shard.has(s)) continue;
          const io::PomdpTables tables = io::make_random_pomdp(1000, 2, 2000, static_cast<std::uint64_t>(s), 0.95);
          const TabularPomdp view = tables.view();
          planning::TabularModelStorage storage;
          if (!storage.build(view)) throw std::runtime_error("the random POMDP fails validation");
          const TabularGenerative& model = storage.model();
          auto root = std::make_unique<sparse::ParticleBelief<int, Profile::kMaxParticles>>();
          sample_root_from_b0(view, size, static_cast<std::uint64_t>(s), *root);
          auto full = std::make_unique<sparse::FullSparsePlanner<TabularGenerative, Profile>>();
          auto adaptive =
              exp2_adaptive ? std::make_unique<sparse::AdaptiveSparsePlanner<TabularGenerative, Profile>>() : nullptr;
          sparse::SparseParams p;
          p.depth = 3;
          p.obs_samples = size;
          p.particles = size;
          p.seed = static_cast<std::uint64_t>(s);
          double tf = 0.0;
          const SparseResult f = timed_plan(*full, model, *root, p, tf);
          if (exp2_adaptive) {
            compare_adaptive(s, f, tf, model, *root,
                             {{with_config(p, kPaperConfig), &paper_series},
                              {with_config(p, kOurConfig), &our_series},
                              {with_config(p, kOurBlindConfig), &blind_series}},
                             *adaptive);
          }
          if (exp2_focused) {
            // The full planner's params: its bounds are on that session's Q.
            double to = 0.0;
            const SparseResult r = timed_plan(*focused_planner, model, *root, p, to);
            focused_series.add(r, focused_planner->stats(), to, s, 0);
            focused_series.check(r, f, tf);
          }
        }
        const std::string name = "exp2 K=N=" + std::to_string(size) + ": full vs adaptive";
        if (exp2_adaptive) {
          rows.push_back(paper_series.json(label(name.c_str(), kPaperConfig)));
          print_row(rows.back());
          rows.push_back(our_series.json(label(name.c_str(), kOurConfig)));
          print_row(rows.back());
          rows.push_back(blind_series.json(label(name.c_str(), kOurBlindConfig)));
          print_row(rows.back());
        }
        if (exp2_focused) {
          rows.push_back(focused_series.json("exp2 K=N=" + std::to_string(size) + ": focused vs full"));
          print_focused_row(rows.back());
        }
      }
    }
    if (json) {
      nlohmann::json out{{"bench", "sparse"}, {"kernels", kernels}, {"rows", rows}, {"threads", focused.threads}};
      if (shard.count > 1) {
        out["shard"] = shard.json();
        out["options"] = {{"seeds", seeds},
                          {"plain_full_seeds", plain_seeds},
                          {"mission_seeds", skip_mission ? 0 : mission_seeds},
                          {"exp2_seeds", skip_exp2 ? 0 : exp2_seeds},
                          {"exp2_sizes", exp2_sizes},
                          {"threads", focused.threads},
                          {"skip_focused", skip_focused},
                          {"only_focused", only_focused},
                          {"focused_full_seeds", focused.full_seeds},
                          {"focused_full_mission_seeds", focused.full_mission_seeds}};
      }
      print_json(out);
    }
    return kExitOk;
  });
}

}  // namespace sextant::cli
