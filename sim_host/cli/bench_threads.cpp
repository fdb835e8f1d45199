// `sextant bench threads`: what worker threads buy the sparse planners
// (docs/benchmarks.md, "Every core"). The paper's Experiment 3 first planning
// session (default scenario, d = 3, C = N = 50) over many seeds, planned by
// the improved full planner (--leaf-expectation) and by the adaptive planner
// (this project's defaults), serially and then with each thread count, all in
// one process. Reported per thread count: the median wall-clock time of a
// session and the speed-up over the serial planner, and whether every session
// gave the serial result bit for bit (it must). The scaling model is measured
// too: the serial fraction (the time of a one-worker run spent outside the
// batches of tasks), the batches per session and the cost of dispatching an
// empty batch on the pool (the synchronisation).
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "bench_stats.hpp"
#include "cli_common.hpp"
#include "planning/planner_threads.hpp"
#include "sextant/beacon/host/scenario_file.hpp"
#include "sparse_cli.hpp"

namespace sextant::cli {
namespace {

using Clock = std::chrono::steady_clock;

// Forwards to an executor and adds up the wall time spent inside its batches.
class TimedExecutor final : public Executor {
 public:
  explicit TimedExecutor(Executor& inner) : inner_(&inner) {}
  [[nodiscard]] std::size_t workers() const override { return inner_->workers(); }
  void run(TaskBatch& batch, std::size_t count) override {
    const Clock::time_point t0 = Clock::now();
    inner_->run(batch, count);
    inside_s += seconds_since(t0);
    ++batches;
  }
  double inside_s = 0.0;
  std::uint64_t batches = 0;

 private:
  Executor* inner_;
};

bool same_result(const SparseResult& a, const SparseResult& b) {
  bool ok = a.action == b.action && a.iterations == b.iterations && a.original_nodes == b.original_nodes &&
            a.stored_nodes == b.stored_nodes && a.outcome == b.outcome;
  for (int i = 0; i < a.num_actions; ++i) ok = ok && same_value(a.ub[i], b.ub[i]) && same_value(a.lb[i], b.lb[i]);
  return ok;
}

// Mean seconds of dispatching a batch of `tasks` empty tasks on `executor`.
double empty_batch_s(Executor& executor, std::size_t tasks) {
  struct Empty final : TaskBatch {
    void run(std::size_t, std::size_t) override {}
  } empty;
  constexpr int kBatches = 2000;
  for (int i = 0; i < 100; ++i) executor.run(empty, tasks);  // the workers are awake
  const Clock::time_point t0 = Clock::now();
  for (int i = 0; i < kBatches; ++i) executor.run(empty, tasks);
  return seconds_since(t0) / kBatches;
}

template <class Planner>
struct Measured {
  std::vector<SparseResult> serial;
  std::vector<double> serial_s;
  double serial_fraction = 0.0;  // median over sessions, one worker
  double batches = 0.0;          // median per session
};

}  // namespace

int bench_threads(int argc, char** argv) {
  CLI::App app{"Worker threads on the sparse planners: speed-up, serial fraction, synchronisation",
               "sextant bench threads"};
  int seeds = 50;
  std::vector<int> counts{2};
  bool json = false;
  app.add_option("--seeds", seeds, "Experiment 3 first planning sessions (seeds 1..N)")->check(CLI::Range(1, 10000));
  app.add_option("--thread-counts", counts, "thread counts to compare with the serial planner, each in [1, 64]")
      ->check(CLI::Range(1, 64))
      ->delimiter(',');
  app.add_flag("--json", json, "print one JSON object on stdout");
  if (auto code = parse_arguments(app, argc, argv)) return *code;
  return run_guarded("sextant bench threads", [&]() -> int {
    const beacon::host::ScenarioFile sc;
    const beacon::BeaconModel model(sc.scenario.model);
    using Full = sparse::FullSparsePlanner<beacon::BeaconModel, Profile>;
    using Adaptive = sparse::AdaptiveSparsePlanner<beacon::BeaconModel, Profile>;
    auto full = std::make_unique<Full>();
    auto adaptive = std::make_unique<Adaptive>();
    std::vector<sparse::ParticleBelief<beacon::Point2, Profile::kMaxParticles>> roots(static_cast<std::size_t>(seeds));
    std::vector<sparse::SparseParams> params;
    for (int s = 1; s <= seeds; ++s) {
      (void)beacon::sample_initial_belief(sc.scenario, 50, static_cast<std::uint64_t>(s),
                                          roots[static_cast<std::size_t>(s - 1)]);
      sparse::SparseParams p;
      p.depth = 3;
      p.obs_samples = 50;
      p.particles = 50;
      p.seed = static_cast<std::uint64_t>(s);
      params.push_back(p);
    }
    const auto full_params = [&](std::size_t i) {
      sparse::SparseParams p = params[i];
      p.leaf_expectation = true;
      return p;
    };
    const NoDeadline none;
    nlohmann::json planners = nlohmann::json::array();
    std::fprintf(stderr, "Experiment 3 first session (d=3, C=N=50), seeds 1..%d; wall-clock medians\n", seeds);

    const auto measure = [&]<class Planner>(Planner& planner, const char* name, auto&& params_of) {
      const auto plan = [&](std::size_t i, typename Planner::Workers* w) {
        if constexpr (requires { planner.iterations(); }) {
          return planner.plan(model, roots[i], params_of(i), none, nullptr, w);
        } else {
          return planner.plan(model, roots[i], params_of(i), none, w);
        }
      };
      Measured<Planner> m;
      // Serial: the planner without workers, the code path of one thread.
      for (std::size_t i = 0; i < roots.size(); ++i) {
        const Clock::time_point t0 = Clock::now();
        m.serial.push_back(plan(i, nullptr));
        m.serial_s.push_back(seconds_since(t0));
      }
      // One worker through the executor interface: the time outside the batches is the serial part.
      {
        SerialExecutor serial;
        TimedExecutor timed(serial);
        typename Planner::Workers workers;
        auto slots = std::make_unique<typename Planner::Workers::Slot[]>(1);
        (void)workers.attach(timed, {slots.get(), 1});
        std::vector<double> fractions, batches;
        for (std::size_t i = 0; i < roots.size(); ++i) {
          timed.inside_s = 0.0;
          timed.batches = 0;
          const Clock::time_point t0 = Clock::now();
          (void)plan(i, &workers);
          const double total = seconds_since(t0);
          fractions.push_back(total > 0 ? (total - timed.inside_s) / total : 0.0);
          batches.push_back(static_cast<double>(timed.batches));
        }
        m.serial_fraction = median(fractions);
        m.batches = median(batches);
      }
      const double t_serial = median(m.serial_s);
      nlohmann::json rows = nlohmann::json::array();
      std::fprintf(stderr, "  %s: serial %.4f s; serial fraction %.4f, %.0f batches per session\n", name, t_serial,
                   m.serial_fraction, m.batches);
      for (const int n : counts) {
        planning::PlannerThreads threads(static_cast<std::size_t>(n));
        SerialExecutor one;
        Executor& executor = threads.executor() != nullptr ? *threads.executor() : one;
        typename Planner::Workers workers;
        auto slots = std::make_unique<typename Planner::Workers::Slot[]>(static_cast<std::size_t>(n));
        (void)workers.attach(executor, {slots.get(), static_cast<std::size_t>(n)});
        std::vector<double> times;
        int identical = 0;
        for (std::size_t i = 0; i < roots.size(); ++i) {
          const Clock::time_point t0 = Clock::now();
          const SparseResult r = plan(i, &workers);
          times.push_back(seconds_since(t0));
          identical += same_result(r, m.serial[i]) ? 1 : 0;
        }
        const double t = median(times);
        const double sync = empty_batch_s(executor, static_cast<std::size_t>(n));
        std::fprintf(stderr,
                     "    %2d threads: %.4f s, speed-up %.2fx, identical to serial %d/%d; empty batch %.2f us\n", n, t,
                     t > 0 ? t_serial / t : 0.0, identical, seeds, sync * 1e6);
        rows.push_back({{"threads", n},
                        {"median_s", t},
                        {"speedup", t > 0 ? t_serial / t : 0.0},
                        {"identical_sessions", identical},
                        {"empty_batch_s", sync}});
      }
      // Amdahl with the synchronisation measured: T(n) = T1 (s + (1 - s) / n) + batches * sync.
      const double sync2 = rows.empty() ? 0.0 : rows.back()["empty_batch_s"].get<double>();
      nlohmann::json projection = nlohmann::json::array();
      for (const int n : {2, 4, 8}) {
        const double t = t_serial * (m.serial_fraction + (1.0 - m.serial_fraction) / n) + m.batches * sync2;
        projection.push_back({{"threads", n}, {"projected_s", t}, {"projected_speedup", t_serial / t}});
        std::fprintf(stderr, "    projection (Amdahl, sync as measured at the last count) %d threads: %.2fx\n", n,
                     t_serial / t);
      }
      planners.push_back({{"planner", name},
                          {"sessions", seeds},
                          {"serial_median_s", t_serial},
                          {"serial_fraction", m.serial_fraction},
                          {"batches_per_session", m.batches},
                          {"rows", rows},
                          {"projection", projection}});
    };
    measure(*full, "improved full (leaf expectation)", full_params);
    measure(*adaptive, "adaptive (ours: gap, root original)", [&](std::size_t i) { return params[i]; });
    if (json) {
      print_json({{"bench", "threads"},
                  {"clock", "wall (steady_clock)"},
                  {"hardware_threads", planning::default_threads()},
                  {"planners", planners}});
    }
    return kExitOk;
  });
}

}  // namespace sextant::cli
