// `sextant bench suite`: closed-loop episodes of every problem that joins the
// suite (its entry in problems.cpp has a `suite` function) under every
// planner, on paired seeds (suite_runner.hpp). A table on stdout (or JSON),
// progress on stderr, and with --out one SVG bar chart per problem.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "bench_stats.hpp"
#include "cli_common.hpp"
#include "problems.hpp"
#include "report/svg_suite.hpp"
#include "suite_runner.hpp"

namespace sextant::cli {
namespace {

// The items of "a,b,c"; an empty item (",b", "a,,c", "a,") stays, as "", so
// that validation names it.
std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items(1);
  for (const char c : text) {
    if (c == ',') {
      items.emplace_back();
    } else {
      items.back() += c;
    }
  }
  return items;
}

std::vector<std::string> suite_problem_names() {
  std::vector<std::string> names;
  for (const Problem& p : problems()) {
    if (p.suite != nullptr) names.emplace_back(p.name);
  }
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

nlohmann::json row_json(const SuiteRow& r) {
  nlohmann::json j = {{"problem", r.problem},
                      {"planner", r.planner},
                      {"episodes", r.episodes},
                      {"mean_return", r.mean_return},
                      {"ci95", r.ci95},
                      {"mean_steps", r.mean_steps},
                      {"median_step_s", r.median_step_s},
                      {"p99_step_s", r.p99_step_s},
                      {"memory_bytes", r.memory_bytes},
                      {"depth", r.depth},
                      {"obs_samples", r.obs_samples},
                      {"particles", r.particles},
                      {"max_iterations", r.max_iterations},
                      {"max_steps", r.max_steps},
                      {"returns", r.returns}};
  j["success_rate"] = r.success_rate ? nlohmann::json(*r.success_rate) : nlohmann::json(nullptr);
  j["success_ci95"] = r.success_ci95 ? nlohmann::json(*r.success_ci95) : nlohmann::json(nullptr);
  j["collisions"] = r.collisions ? nlohmann::json(*r.collisions) : nlohmann::json(nullptr);
  return j;
}

}  // namespace

int bench_suite(int argc, char** argv) {
  CLI::App app{
      "Closed-loop episodes of every problem in the suite under every planner: the adaptive and full\n"
      "sparse planners and the baselines (QMDP-style greedy, best open-loop sequence, random), on\n"
      "paired seeds (episode e of every planner meets the same world). Reports per problem and\n"
      "planner the mean discounted return with its 95% interval, the success rate and collisions\n"
      "where the problem has them, the median and p99 planning time per step (CPU time of the\n"
      "thread) and the planner's memory. Build in Release for meaningful times.",
      "bench suite"};
  std::string problems_text, planners_text;
  SuiteOptions o;
  bool json = false;
  std::string out_dir;
  app.add_option("--problems", problems_text, "comma-separated problems (default: every problem in the suite)");
  app.add_option("--planners", planners_text,
                 "comma-separated planners: " + joined(suite_planner_names()) + " (default: all)");
  app.add_option("--episodes", o.episodes, "episodes per problem and planner, in [1, 100000] (default 200)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--budget-ms", o.budget_ms, "planning deadline per step in ms, in [0, 1e6]; 0 is none (default 0)")
      ->check(finite_range(0.0, 1e6));
  app.add_option("--seed", o.seed, "seed of episode 0 (episode e uses mix64(seed + e)), in [0, 2^64 - 1]")
      ->check(seed_value());
  app.add_option("--depth", o.depth, "tree depth of the sparse planners (and QMDP's lookahead + 1), in [1, 4]")
      ->check(CLI::Range(1, Profile::kMaxDepth));
  app.add_option("--obs-samples", o.obs_samples, "C, at least 1 and at most each problem's profile holds")
      ->check(CLI::Range(1, kFlagMaxObsSamples));
  app.add_option("--particles", o.particles,
                 "N, the planners' and the filter's particles, at least 1 and at most each problem's profile holds")
      ->check(CLI::Range(1, kFlagMaxParticles));
  app.add_option("--max-iterations", o.max_iterations, "the adaptive planner's iteration budget, in [0, 2000]")
      ->check(CLI::Range(0, Profile::kMaxIterations));
  app.add_option("--max-steps", o.max_steps, "the episode's step cap, in [1, 10000]")->check(CLI::Range(1, 10000));
  app.add_flag("--json", json, "print one JSON object");
  app.add_option("--out", out_dir, "write suite_<problem>.svg (bars with 95% intervals) into this directory");
  if (const auto code = parse_arguments(app, argc, argv)) return *code;

  const std::vector<std::string> available = suite_problem_names();
  std::vector<std::string> chosen = problems_text.empty() ? available : split_list(problems_text);
  for (const std::string& name : chosen) {
    const Problem* p = find_problem(name);
    if (p == nullptr || p->suite == nullptr) {
      std::cerr << "bench suite: --problems: expected a comma-separated list of " << joined(available) << ", got '"
                << name << "'" << (p != nullptr ? " (a problem that is not in the suite)" : "") << "\n";
      return kExitUsage;
    }
  }
  if (!planners_text.empty()) {
    o.planners = split_list(planners_text);
    for (const std::string& name : o.planners) {
      const auto& known = suite_planner_names();
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        std::cerr << "bench suite: --planners: expected a comma-separated list of " << joined(known) << ", got '"
                  << name << "'\n";
        return kExitUsage;
      }
    }
  }

  return run_guarded("bench suite", [&]() -> int {
    // Every chosen problem's planners must hold the C and N asked for,
    // checked before the first episode rather than at its problem's turn.
    for (const std::string& name : chosen) check_fits(find_problem(name)->capacity, o.obs_samples, o.particles, name);
    if (!out_dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(out_dir, ec);
      if (ec || !std::filesystem::is_directory(out_dir)) {
        throw InputError("--out: cannot create the directory '" + out_dir + "': " + ec.message());
      }
    }
    std::vector<SuiteRow> rows;
    for (const std::string& name : chosen) {
      const std::vector<SuiteRow> r = find_problem(name)->suite(o);
      rows.insert(rows.end(), r.begin(), r.end());
    }
    const std::string where = cpu_model();
    if (!out_dir.empty()) {
      for (const std::string& name : chosen) {
        std::vector<report::SuiteBar> bars;
        for (const SuiteRow& r : rows) {
          if (r.problem == name) bars.push_back({r.planner, r.mean_return, r.ci95});
        }
        const std::string path = (std::filesystem::path(out_dir) / ("suite_" + name + ".svg")).string();
        std::ofstream f(path);
        f << report::suite_svg(name, bars,
                               std::to_string(o.episodes) + " episodes per planner, seed " + std::to_string(o.seed) +
                                   "; " + where);
        if (!f) throw InputError("--out: cannot write '" + path + "'");
      }
    }
    if (json) {
      nlohmann::json j;
      j["benchmark"] = "suite";
      j["machine"] = where;
      j["episodes"] = o.episodes;
      j["seed"] = o.seed;
      j["budget_ms"] = o.budget_ms;
      j["rows"] = nlohmann::json::array();
      for (const SuiteRow& r : rows) j["rows"].push_back(row_json(r));
      print_json(j);
      return kExitOk;
    }
    std::printf("suite: %d episodes per problem and planner, paired seeds from %llu, budget %s; machine: %s\n\n",
                o.episodes, static_cast<unsigned long long>(o.seed),
                o.budget_ms > 0.0 ? (shortest_text(o.budget_ms) + " ms per step").c_str() : "none (iteration budget)",
                where.c_str());
    std::printf(
        "| problem | planner | mean discounted return (95%% CI) | success | collisions | steps | median / p99 "
        "plan (ms) | memory (bytes) | d, C, N, iterations |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const SuiteRow& r : rows) {
      const std::string success = r.success_rate ? shortest_text(*r.success_rate * 100.0).substr(0, 5) + "%" : "-";
      const std::string collisions = r.collisions ? std::to_string(*r.collisions) : "-";
      std::printf("| %s | %s | %.3f +- %.3f | %s | %s | %.1f | %.3f / %.3f | %zu | %d, %d, %d, %d |\n",
                  r.problem.c_str(), r.planner.c_str(), r.mean_return, r.ci95, success.c_str(), collisions.c_str(),
                  r.mean_steps, r.median_step_s * 1e3, r.p99_step_s * 1e3, r.memory_bytes, r.depth, r.obs_samples,
                  r.particles, r.max_iterations);
    }
    return kExitOk;
  });
}

}  // namespace sextant::cli
