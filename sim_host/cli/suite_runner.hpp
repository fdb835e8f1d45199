#pragma once
// The episodes of `sextant bench suite` for one problem: every planner (the
// adaptive, full and focused sparse planners, and the baselines of core's
// sextant/baseline/) flies `episodes` closed-loop episodes of the problem's
// model. Episode e draws its true start, the world's transitions and
// readings and the robot's initial particles from seed mix64(seed + e) and
// the world purpose, so every planner meets the same worlds (paired seeds);
// the worlds part only where the planners' actions differ. The robot's side
// is core's replanning loop (particle filter, then plan); the world is the
// model itself. An episode ends when the problem says it is done, or after
// max_steps.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench_stats.hpp"
#include "cli_common.hpp"
#include "io/cpu_clock.hpp"
#include "sextant/baseline/open_loop.hpp"
#include "sextant/baseline/qmdp_greedy.hpp"
#include "sextant/baseline/random_policy.hpp"
#include "sextant/model/knowledge.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/replanning_loop.hpp"
#include "sparse_cli.hpp"
#include "suite_types.hpp"

namespace sextant::cli {

// The planners of the suite, in the order of its tables.
inline const std::vector<std::string>& suite_planner_names() {
  static const std::vector<std::string> names = {"adaptive", "full", "focused", "qmdp", "open-loop", "random"};
  return names;
}

// What a problem tells the suite about itself.
template <typename Model>
struct SuiteProblem {
  using State = typename Model::State;
  std::string name;
  const Model* model = nullptr;
  // The true start and particle i of the robot's initial belief, each from
  // the stream it is given.
  std::function<State(const RandomStream&, std::uint32_t)> sample_initial;
  // The robot's initial belief, when it is not drawn by sample_initial: the
  // given particles (e.g. one per configuration of a discrete start, an
  // exact belief); the planners still draw their N from them.
  struct GivenBelief {
    int particles = 0;
    std::function<State(std::uint32_t)> particle;  // particle i of them
  };
  std::optional<GivenBelief> given_belief;
  // The episode is over (an absorbing end state); nullptr: never.
  std::function<bool(const State&)> done;
  // Scored per step from the state the action was taken in: a success (once
  // is enough for the episode), a collision (counted). nullptr: the problem
  // has none.
  std::function<bool(const State&, int)> success;
  std::function<bool(const State&, int)> collision;
  // Appended to the planner names of the rows ("adaptive+h"), when a problem
  // runs the planners again on a variant of its model (e.g. with problem
  // knowledge at the frontier); and the planners that variant runs (empty: all).
  std::string planner_suffix;
  std::vector<std::string> only_planners;
  // The problem's planner settings and episode cap (SuiteOptions overrides them).
  int depth = 3, obs_samples = 20, particles = 50, max_iterations = 200, max_steps = 50;
};

namespace suite_detail {

inline double ci95_half_width(const std::vector<double>& v, double mean) {
  if (v.size() < 2) return 0.0;
  double s = 0.0;
  for (const double x : v) s += (x - mean) * (x - mean);
  return 1.96 * std::sqrt(s / static_cast<double>(v.size() - 1)) / std::sqrt(static_cast<double>(v.size()));
}

template <typename Model, typename Planner, typename P = Profile>
SuiteRow run_planner(const SuiteProblem<Model>& p, const std::string& planner_name, const SuiteOptions& o) {
  using State = typename Model::State;
  using Belief = sparse::ParticleBelief<State, P::kMaxParticles>;
  const Model& model = *p.model;
  SuiteRow row;
  row.problem = p.name;
  row.planner = planner_name;
  row.depth = o.depth > 0 ? o.depth : p.depth;
  row.obs_samples = o.obs_samples > 0 ? o.obs_samples : p.obs_samples;
  row.particles = o.particles > 0 ? o.particles : p.particles;
  row.max_iterations = o.max_iterations >= 0 ? o.max_iterations : p.max_iterations;
  row.max_steps = o.max_steps > 0 ? o.max_steps : p.max_steps;
  sparse::SparseParams params;
  params.depth = row.depth;
  params.obs_samples = row.obs_samples;
  params.particles = row.particles;
  params.max_iterations = row.max_iterations;

  auto planner = std::make_unique<Planner>();
  row.memory_bytes = sizeof(Planner);
  std::vector<double> step_s;
  std::int64_t collisions = 0, successes = 0, steps_total = 0;
  constexpr std::uint64_t kWorldKey = 0x5017E000ull;
  for (int e = 0; e < o.episodes; ++e) {
    const std::uint64_t seed = mix64(o.seed + static_cast<std::uint64_t>(e));
    const RandomStream start(seed, kWorldKey, Purpose::world);
    State truth = p.sample_initial(start, 0);
    Belief belief;
    const RandomStream prior(seed, kWorldKey + 1, Purpose::filter);
    if (p.given_belief) {
      (void)belief.assign_drawn(static_cast<std::size_t>(p.given_belief->particles),
                                [&](std::size_t i) { return p.given_belief->particle(static_cast<std::uint32_t>(i)); });
    } else {
      (void)belief.assign_drawn(static_cast<std::size_t>(row.particles),
                                [&](std::size_t i) { return p.sample_initial(prior, static_cast<std::uint32_t>(i)); });
    }
    if constexpr (requires { planner->reset(); }) planner->reset();
    sparse::ReplanningLoop<Model, Planner, P::kMaxParticles> loop(model, *planner, params, seed);
    loop.start(belief);
    double ret = 0.0, g = 1.0;
    bool succeeded = false;
    typename Model::Observation z{};
    int t = 0;
    for (; t < row.max_steps; ++t) {
      const SteadyDeadline deadline(o.budget_ms);
      const double c0 = io::thread_cpu_seconds();
      const auto s = loop.step(t == 0 ? nullptr : &z, deadline);
      step_s.push_back(io::thread_cpu_seconds() - c0);
      const int a = s.action;
      if (p.success && p.success(truth, a)) succeeded = true;
      if (p.collision && p.collision(truth, a)) ++collisions;
      ret += g * model.reward(truth, a);
      g *= model.discount();
      const auto u = static_cast<std::uint32_t>(t);
      truth = model.step(truth, a, RandomStream(seed, child_key(kWorldKey, u, 0), Purpose::world), 0);
      z = model.sample_observation(truth, a, RandomStream(seed, child_key(kWorldKey, u, 1), Purpose::world), 0);
      if (p.done && p.done(truth)) {
        ++t;
        break;
      }
    }
    steps_total += t;
    if (succeeded) ++successes;
    row.returns.push_back(ret);
    if (o.progress && ((e + 1) % 20 == 0 || e + 1 == o.episodes)) {
      double sum = 0.0;
      for (const double r : row.returns) sum += r;
      std::fprintf(stderr, "suite: %s / %s: %d/%d episodes, mean return %.3f\n", p.name.c_str(), planner_name.c_str(),
                   e + 1, o.episodes, sum / static_cast<double>(row.returns.size()));
    }
  }
  row.episodes = o.episodes;
  double sum = 0.0;
  for (const double r : row.returns) sum += r;
  row.mean_return = row.returns.empty() ? 0.0 : sum / static_cast<double>(row.returns.size());
  row.ci95 = ci95_half_width(row.returns, row.mean_return);
  if (p.success) {
    const double rate = static_cast<double>(successes) / static_cast<double>(o.episodes);
    row.success_rate = rate;
    row.success_ci95 = 1.96 * std::sqrt(rate * (1.0 - rate) / static_cast<double>(o.episodes));
  }
  if (p.collision) row.collisions = collisions;
  row.mean_steps = static_cast<double>(steps_total) / static_cast<double>(o.episodes);
  row.median_step_s = median(step_s);
  row.p99_step_s = quantile(step_s, 0.99);
  return row;
}

}  // namespace suite_detail

// One row per planner the options name (all by default), in suite order. P:
// the planners' capacities (the default profile unless the problem has its own).
template <typename Model, typename P = Profile>
std::vector<SuiteRow> run_suite_problem(const SuiteProblem<Model>& p, const SuiteOptions& o) {
  std::vector<SuiteRow> rows;
  for (const std::string& name : suite_planner_names()) {
    if (!o.planners.empty() && std::find(o.planners.begin(), o.planners.end(), name) == o.planners.end()) continue;
    if (!p.only_planners.empty() &&
        std::find(p.only_planners.begin(), p.only_planners.end(), name) == p.only_planners.end()) {
      continue;
    }
    const std::string label = name + p.planner_suffix;
    if (name == "adaptive") {
      rows.push_back(suite_detail::run_planner<Model, sparse::AdaptiveSparsePlanner<Model, P>, P>(p, label, o));
    } else if (name == "full") {
      rows.push_back(suite_detail::run_planner<Model, sparse::FullSparsePlanner<Model, P>, P>(p, label, o));
    } else if (name == "focused") {
      rows.push_back(suite_detail::run_planner<Model, sparse::FocusedSparsePlanner<Model, P>, P>(p, label, o));
    } else if (name == "qmdp") {
      rows.push_back(suite_detail::run_planner<Model, baseline::QmdpGreedyPolicy<Model, P>, P>(p, label, o));
    } else if (name == "open-loop") {
      rows.push_back(suite_detail::run_planner<Model, baseline::OpenLoopPolicy<Model, P>, P>(p, label, o));
    } else {
      rows.push_back(suite_detail::run_planner<Model, baseline::RandomPolicy<Model, P>, P>(p, label, o));
    }
  }
  return rows;
}

}  // namespace sextant::cli
