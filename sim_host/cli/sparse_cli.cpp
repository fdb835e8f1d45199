#include "sparse_cli.hpp"

#include <cmath>
#include <sstream>
#include <tuple>

#include "cli_common.hpp"
#include "io/cpu_clock.hpp"
#include "planning/planner_threads.hpp"
#include "planning/sparse_planners.hpp"

namespace sextant::cli {

void add_planner_options(CLI::App& app, SparseCliOptions& o, bool planner_required) {
  std::string names;
  for (const sparse::PlannerInfo& p : sparse::kPlanners) {
    names += (names.empty() ? "" : " | ") + std::string(p.name);
  }
  auto* planner = app.add_option("--planner", o.planner, names)->check(CLI::IsMember(planning::sparse_planner_names()));
  if (planner_required) planner->required();
  app.add_option("--depth", o.depth, "observation levels below the root (d)")->check(CLI::Range(1, Profile::kMaxDepth));
  app.add_option("--obs-samples", o.obs_samples,
                 "observation samples per propagated node (C, the paper's K), at least 1 and at most the "
                 "problem's profile holds (`sextant problems` lists it)")
      ->check(CLI::Range(1, kFlagMaxObsSamples));
  app.add_option("--particles", o.particles,
                 "particles per belief (N), at least 1 and at most the problem's profile holds (`sextant problems`)")
      ->check(CLI::Range(1, kFlagMaxParticles));
  app.add_option("--strategy", o.strategy,
                 "topology refinement: gap (default: the bound overlap) | random (the paper's experiments)")
      ->check(CLI::IsMember({"random", "gap"}));
  app.add_option("--initial-original-fraction", o.initial_original_fraction,
                 "fraction of propagated nodes original at the start (1 = tau_Z, 0 = tau_O; "
                 "default: 0.15 for random as in the paper, 0 for gap)")
      ->check(finite_range(0.0, 1.0));
  app.add_option("--initial-original-depth", o.initial_original_depth,
                 "propagated nodes at depths below this start original too (default: 1, the root's, for gap "
                 "without --initial-original-fraction; otherwise 0)")
      ->check(CLI::Range(0, Profile::kMaxDepth));
  app.add_option("--switch-per-iteration", o.switch_per_iteration, "simplified nodes switched back per iteration")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--lb-rule", o.lb_rule,
                 "certified (default) | blind (certified, tighter: the best 'act, then repeat one action' "
                 "policy at the first simplified node) | paper (not certified)")
      ->check(CLI::IsMember({"certified", "blind", "paper"}));
  app.add_option("--max-iterations", o.max_iterations, "refinement iterations after iteration 0")
      ->check(CLI::Range(0, Profile::kMaxIterations));
  app.add_option("--deadline-ms", o.deadline_ms, "planning deadline in milliseconds (0: none)")
      ->check(finite_range(0.0, 1e9));
  app.add_option("--seed", o.seed, "random seed, an integer in [0, 2^64 - 1]")->check(seed_value());
  app.add_option("--stored-depth", o.stored_depth,
                 "posterior levels kept in the pool (0: as deep as the profile allows)")
      ->check(CLI::Range(0, Profile::kMaxStoredDepth));
  app.add_flag("--leaf-expectation", o.leaf_expectation,
               "deepest level of a state-only reward: weighted mean reward of the propagated particles "
               "instead of C sampled children (speeds up both planners)");
  add_threads_option(app, o.threads);
  app.add_flag("--json", o.json, "print one JSON object on stdout");
}

void check_fits(const ProfileCapacity& cap, int obs_samples, int particles, std::string_view problem) {
  for (const auto& [flag, value, most] : {std::tuple{"--obs-samples", obs_samples, cap.obs_samples},
                                          std::tuple{"--particles", particles, cap.particles}}) {
    if (value <= most) continue;
    throw UsageError(std::string(flag) + ": at most " + std::to_string(most) + " for problem " + std::string(problem) +
                     " (its planner profile '" + std::string(cap.profile) + "'), got " + std::to_string(value));
  }
}

void add_threads_option(CLI::App& app, int& threads) {
  app.add_option("--threads", threads,
                 "worker threads of the planner, in [1, " + std::to_string(threads::ThreadPool::kMaxWorkers) +
                     "] (default: every core of this machine); the results are the same for every count")
      ->check(CLI::Range(1, static_cast<int>(threads::ThreadPool::kMaxWorkers)));
}

std::size_t thread_count(const SparseCliOptions& o) {
  return o.threads > 0 ? static_cast<std::size_t>(o.threads) : planning::default_threads();
}

sparse::SparseParams to_params(const SparseCliOptions& o) {
  sparse::SparseParams p;
  p.depth = o.depth;
  p.obs_samples = o.obs_samples;
  p.particles = o.particles;
  p.strategy = parse_strategy(o.strategy);
  const bool random = p.strategy == sparse::Strategy::random;
  p.initial_original_fraction =
      o.initial_original_fraction >= 0.0 ? o.initial_original_fraction : default_initial_original_fraction(p.strategy);
  // An explicit fraction names the start topology exactly (0 = tau_O, as for `exact`).
  const bool root_by_default = !random && o.initial_original_fraction < 0.0;
  p.initial_original_depth = o.initial_original_depth >= 0 ? o.initial_original_depth : (root_by_default ? 1 : 0);
  p.switch_per_iteration = o.switch_per_iteration;
  p.lb_rule = parse_lb_rule(o.lb_rule);
  p.max_iterations = o.max_iterations;
  p.stored_depth = o.stored_depth;
  p.leaf_expectation = o.leaf_expectation;
  p.seed = o.seed;
  return p;
}

SteadyDeadline::SteadyDeadline(double ms)
    : end_(std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                  std::chrono::duration<double, std::milli>(ms))),
      never_(!(ms > 0.0)) {}

bool SteadyDeadline::expired() const { return !never_ && std::chrono::steady_clock::now() >= end_; }

void IterationClock::on_iteration(const IterationReport&) { times.push_back(elapsed()); }

double IterationClock::elapsed() const { return io::seconds_since(start); }

namespace {
nlohmann::json numbers(const double* v, int n) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < n; ++i) a.push_back(std::isfinite(v[i]) ? nlohmann::json(v[i]) : nlohmann::json(nullptr));
  return a;
}
}  // namespace

template <int A>
nlohmann::json result_json_for(const std::string& planner, const sparse::SparseResult<A>& r,
                               std::span<const sparse::IterationRecord<A>> iterations, const std::vector<double>& times,
                               double time_s, const sparse::SparseParams& params) {
  nlohmann::json j;
  j["planner"] = planner;
  j["action"] = r.action;
  j["time_s"] = time_s;
  j["status"] = to_string(r.status);
  j["outcome"] = sparse::to_string(r.outcome);
  j["bounds_valid"] = r.bounds_valid;
  j["total_nodes"] = r.total_nodes;
  j["original_nodes"] = r.original_nodes;
  j["depth"] = params.depth;
  j["obs_samples"] = params.obs_samples;
  j["particles"] = params.particles;
  j["seed"] = params.seed;
  j["leaf_expectation"] = params.leaf_expectation;
  j["theorem3"] = {{"v_max", r.guarantee.v_max},
                   {"lambda", r.guarantee.lambda},
                   {"error_bound", r.guarantee.error_bound},
                   {"confidence", r.guarantee.confidence}};
  if (planner == "full") {
    j["q"] = numbers(r.q, r.num_actions);
  } else {
    j["certified"] = r.certified;
    j["regret_bound"] = std::isfinite(r.regret_bound) ? nlohmann::json(r.regret_bound) : nlohmann::json(nullptr);
    if (planner == "focused") {
      j["bounds"] = "on the full planner's Q on the same samples";
      j["estimate"] = numbers(r.q, r.num_actions);
      j["estimate_kind"] = "an estimate of the full planner's Q (blind rollouts where not expanded), not a bound";
    } else {
      j["lb_rule"] = params.lb_rule == sparse::LbRule::paper ? "paper (not certified)" : to_string(params.lb_rule);
      j["strategy"] = to_string(params.strategy);
      j["initial_original_fraction"] = params.initial_original_fraction;
      j["initial_original_depth"] = params.initial_original_depth;
    }
    j["ub"] = numbers(r.ub, r.num_actions);
    j["lb"] = numbers(r.lb, r.num_actions);
    j["stored_nodes"] = r.stored_nodes;
    j["pool_exhausted"] = r.pool_exhausted;
    nlohmann::json its = nlohmann::json::array();
    for (std::size_t i = 0; i < iterations.size(); ++i) {
      its.push_back({{"ub", numbers(iterations[i].ub, r.num_actions)},
                     {"lb", numbers(iterations[i].lb, r.num_actions)},
                     {"original_nodes", iterations[i].original_nodes},
                     {"time_s", i < times.size() ? times[i] : time_s}});
    }
    j["iterations"] = its;
  }
  return j;
}

template <int A>
std::string result_text_for(const std::string& planner, const sparse::SparseResult<A>& r,
                            std::span<const sparse::IterationRecord<A>> iterations, const std::vector<double>& times,
                            double time_s, const sparse::SparseParams& params) {
  std::ostringstream s;
  s.precision(6);
  s << planner << " sparse sampling: d=" << params.depth << " C=" << params.obs_samples << " N=" << params.particles
    << " seed=" << params.seed << (params.leaf_expectation ? " (leaf expectation)" : "") << "\n";
  if (planner == "full") {
    for (int a = 0; a < r.num_actions; ++a) s << "  Q_hat(a" << a << ") = " << r.q[a] << "\n";
  } else {
    for (std::size_t i = 0; i < iterations.size(); ++i) {
      s << "  iteration " << i << " (" << iterations[i].original_nodes << " original nodes, "
        << (i < times.size() ? times[i] : time_s) << " s):";
      for (int a = 0; a < r.num_actions; ++a)
        s << " a" << a << " [" << iterations[i].lb[a] << ", " << iterations[i].ub[a] << "]";
      s << "\n";
    }
  }
  if (planner == "focused") {
    s << "  bounds on the full planner's Q on the same samples (" << r.iterations << " trials):";
    for (int a = 0; a < r.num_actions; ++a) s << " a" << a << " [" << r.lb[a] << ", " << r.ub[a] << "]";
    s << "\n  estimates (not bounds; an uncertified session chooses by them):";
    for (int a = 0; a < r.num_actions; ++a) s << " a" << a << " " << r.q[a];
    s << "\n";
  }
  s << "action " << r.action << "; outcome: " << sparse::to_string(r.outcome);
  if (planner == "adaptive" || planner == "focused") {
    s << "; " << (r.certified ? "certified" : "not certified") << ", regret bound " << r.regret_bound;
    if (planner == "adaptive" && params.lb_rule == sparse::LbRule::paper)
      s << " (paper lb rule: not a certified bound)";
  }
  s << "\n" << r.original_nodes << " of " << r.total_nodes << " propagated nodes original; " << time_s << " s\n";
  s << "Theorem 3: |error| <= " << r.guarantee.error_bound << " with probability >= " << r.guarantee.confidence
    << " (lambda " << r.guarantee.lambda << ", V_max " << r.guarantee.v_max << ")\n";
  return s.str();
}

// The printers for each action count a profile has: the default profile's
// 4, Laser Tag's 5, precise beacon's 9 and RockSample's 16
// (apps/*/include/sextant/*/*_profile.hpp).
#define SEXTANT_RESULT_PRINTERS(A)                                                                                    \
  template nlohmann::json result_json_for<A>(const std::string&, const sparse::SparseResult<A>&,                      \
                                             std::span<const sparse::IterationRecord<A>>, const std::vector<double>&, \
                                             double, const sparse::SparseParams&);                                    \
  template std::string result_text_for<A>(const std::string&, const sparse::SparseResult<A>&,                         \
                                          std::span<const sparse::IterationRecord<A>>, const std::vector<double>&,    \
                                          double, const sparse::SparseParams&);
SEXTANT_RESULT_PRINTERS(Profile::kMaxActions)
SEXTANT_RESULT_PRINTERS(5)
SEXTANT_RESULT_PRINTERS(9)
SEXTANT_RESULT_PRINTERS(16)
#undef SEXTANT_RESULT_PRINTERS

}  // namespace sextant::cli
