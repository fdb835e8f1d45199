// `sextant run`: a closed-loop mission in the host simulator (docs/cli.md).
// Beacon (the default): the firmware's mission loop (firmware/mission_loop.hpp:
// gate the reading, filter, plan, act, report) runs the beacon application on
// the simulator's board (apps/beacon/host sim_board.hpp); the simulated world
// applies each command to the truth and produces the next reading, after fault
// injection (the scenario's "faults" or --dropout/--outliers/...). Other
// problems fly the same loop on a board whose world is their model
// (cli/model_run.hpp). Progress per step on stderr, a summary (or
// one JSON object) on stdout, and with --out DIR: trajectory.csv,
// trajectory.svg and bounds.svg (the first planning session's root bounds).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli_common.hpp"
#include "fault_flags.hpp"
#include "planning/planner_threads.hpp"
#include "planning/sparse_planners.hpp"
#include "problems.hpp"
#include "report/svg_bounds.hpp"
#include "sextant/beacon/firmware_profiles.hpp"
#include "sextant/beacon/host/faults.hpp"
#include "sextant/beacon/host/scenario_file.hpp"
#include "sextant/beacon/host/sim_board.hpp"
#include "sextant/beacon/host/trajectory_svg.hpp"
#include "sparse_cli.hpp"

namespace sextant::cli {
namespace {

struct StepRecord {
  int action = 0;
  beacon::Point2 truth_before, truth_after, mean;
  double reward = 0.0;
  bool collided = false, at_goal = false;
  double planning_s = 0.0;
  std::string outcome;
  int iterations = 0;
};

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

struct RunChoice {
  beacon::host::ProfileKind profile = beacon::host::ProfileKind::default_profile;
  beacon::host::FaultConfig faults{};
};

int run_with(const beacon::host::ScenarioFile& sc, const SparseCliOptions& o, int steps, const std::string& out_dir,
             const RunChoice& choice) {
  const std::optional<sparse::PlannerKind> kind = sparse::find_planner(o.planner);
  if (!kind) {
    throw UsageError("--planner: expected one of " + planning::sparse_planner_list() + ", got '" + o.planner + "'");
  }
  // --profile mcu runs exactly what the firmware images run (their settings);
  // the default profile takes the planner flags.
  firmware::MissionConfig config = beacon::DefaultFirmware::config();
  if (choice.profile == beacon::host::ProfileKind::mcu) {
    config = beacon::McuFirmware::config();
  } else {
    config.planner = to_params(o);
    config.filter_particles = o.particles;
  }
  if (o.deadline_ms > 0.0) config.plan_budget_us = static_cast<std::uint64_t>(o.deadline_ms * 1000.0);
  if (config.filter_particles > static_cast<int>(beacon::DefaultFirmware::kMaxFilterParticles)) {
    throw std::runtime_error("--particles: at most " + std::to_string(beacon::DefaultFirmware::kMaxFilterParticles));
  }
  planning::PlannerThreads threads(thread_count(o));
  auto fw = beacon::host::make_in_process_firmware(sc.scenario, choice.profile, *kind, config, o.deadline_ms > 0.0,
                                                   threads.executor());

  std::vector<StepRecord> records;
  std::vector<beacon::host::TrajectoryStep> plot_steps;
  report::BoundsSeries first_bounds;
  bool filter_failures = false;
  beacon::host::LoopOptions lo;
  lo.steps = steps;
  lo.seed = o.seed;
  lo.faults = choice.faults;
  lo.on_cycle = [&](const beacon::host::CycleInfo& c) {
    const beacon::host::CycleOutput& out = *c.output;
    StepRecord rec;
    rec.action = out.command.acted ? static_cast<int>(out.command.action) : -1;
    rec.truth_before = c.truth_before;
    rec.truth_after = c.truth_after;
    if (!out.records.empty())
      rec.mean = {out.records.back().summary[0],
                  out.records.back().summary[1]};  // the beacon summary: mean x, mean y, spread
    rec.reward = c.reward;
    rec.collided = c.collided;
    rec.at_goal = c.at_goal;
    rec.planning_s = c.wall_s;
    const bool planned = !out.records.empty() && out.records.back().mode == hal::LoopMode::acting;
    rec.outcome =
        planned ? out.plan_outcome
                : std::string(hal::to_string(out.records.empty() ? hal::LoopMode::holding : out.records.back().mode));
    rec.iterations = planned ? out.plan_iterations : 0;
    for (const std::string& line : out.logs) {
      if (line.find("filter:") == 0) filter_failures = true;
      std::fprintf(stderr, "step %d: firmware: %s\n", c.step + 1, line.c_str());
    }
    beacon::host::TrajectoryStep ps;
    ps.truth = rec.truth_before;
    ps.particles = out.particles;
    plot_steps.push_back(std::move(ps));
    if (c.step == 0) {
      first_bounds.ub = out.iteration_ub;
      first_bounds.lb = out.iteration_lb;
    }
    records.push_back(rec);
    std::fprintf(stderr,
                 "step %d/%d: action %d, cycle %.3f s (%s, %d iterations); true (%.2f, %.2f) -> (%.2f, %.2f), "
                 "belief mean (%.2f, %.2f), reward %.2f%s%s\n",
                 c.step + 1, steps, rec.action, rec.planning_s, rec.outcome.c_str(), rec.iterations, rec.truth_before.x,
                 rec.truth_before.y, rec.truth_after.x, rec.truth_after.y, rec.mean.x, rec.mean.y, rec.reward,
                 c.collided ? ", COLLISION" : "", c.at_goal ? ", goal reached" : "");
  };
  const beacon::host::LoopResult result = beacon::host::run_closed_loop(sc.scenario, lo, *fw);
  const nlohmann::json firmware_json = fw->describe();
  const bool reached = result.reached_goal;
  const int collisions = result.collisions;
  const double total_reward = result.total_reward;
  const double planning_s = result.planning_time_s;
  const std::size_t memory_bytes = firmware_json.value("workspace_bytes", std::size_t{0});

  if (!out_dir.empty()) {
    const std::filesystem::path dir(out_dir);
    std::filesystem::create_directories(dir);
    std::ostringstream csv;
    csv << "step,action,true_x,true_y,next_true_x,next_true_y,belief_mean_x,belief_mean_y,reward,collided,at_goal,"
           "planning_time_s,outcome,iterations\n";
    for (std::size_t i = 0; i < records.size(); ++i) {
      const StepRecord& r = records[i];
      csv << i << "," << r.action << "," << r.truth_before.x << "," << r.truth_before.y << "," << r.truth_after.x << ","
          << r.truth_after.y << "," << r.mean.x << "," << r.mean.y << "," << r.reward << "," << (r.collided ? 1 : 0)
          << "," << (r.at_goal ? 1 : 0) << "," << r.planning_s << "," << r.outcome << "," << r.iterations << "\n";
    }
    write_file(dir / "trajectory.csv", csv.str());
    const beacon::Point2 last = records.empty() ? sc.scenario.true_start : records.back().truth_after;
    write_file(dir / "trajectory.svg", beacon::host::trajectory_svg(sc.scenario, plot_steps, last,
                                                                    "beacon mission, " + o.planner + " planner, seed " +
                                                                        std::to_string(o.seed)));
    write_file(dir / "bounds.svg",
               report::bounds_svg(first_bounds, "root bounds of the first planning session (" + o.planner + ")"));
  }

  if (o.json) {
    nlohmann::json j;
    j["reached_goal"] = reached;
    j["collisions"] = collisions;
    j["steps"] = static_cast<int>(records.size());
    j["total_reward"] = total_reward;
    j["planning_time_s"] = planning_s;
    j["actions"] = nlohmann::json::array();
    for (const auto& r : records) j["actions"].push_back(r.action);
    j["planner"] = o.planner;
    j["memory_bytes"] = memory_bytes;
    j["threads"] = firmware_json.value("threads", std::size_t{1});
    const nlohmann::json extra = beacon::host::loop_result_json(result, firmware_json);
    for (const char* key : {"holds", "readings", "faults", "firmware"}) j[key] = extra[key];
    j["filter_weight_failures"] = filter_failures;
    j["final_position"] = {records.empty() ? sc.scenario.true_start.x : records.back().truth_after.x,
                           records.empty() ? sc.scenario.true_start.y : records.back().truth_after.y};
    print_json(j);
  } else {
    std::printf("%s after %zu steps; %d collisions; total reward %.2f; planning time %.3f s (%s planner, %zu bytes)\n",
                reached ? "goal reached" : "goal NOT reached", records.size(), collisions, total_reward, planning_s,
                o.planner.c_str(), memory_bytes);
    if (!out_dir.empty()) std::printf("wrote %s/{trajectory.csv,trajectory.svg,bounds.svg}\n", out_dir.c_str());
  }
  return kExitOk;
}

}  // namespace

int cmd_run(int argc, char** argv) {
  CLI::App app{"A closed-loop mission in the host simulator (default: the beacon mission)", "sextant run"};
  SparseCliOptions o;
  std::string scenario_path, out_dir;
  int steps = 0;
  std::string problem;
  add_problem_option(app, problem);
  app.add_option("--scenario", scenario_path, "beacon scenario file (JSON); default: the built-in one");
  std::string pomdp_path;
  app.add_option("--pomdp", pomdp_path, "Cassandra .POMDP file (--problem tabular)");
  app.add_option("--steps", steps, "steps at most (default: the scenario's)")->check(CLI::Range(1, 1000));
  app.add_option("--out", out_dir, "write trajectory.csv, trajectory.svg and bounds.svg into this directory");
  add_planner_options(app, o, false);
  std::string profile = "default";
  app.add_option("--profile", profile, "default: the planner flags; mcu: the firmware images' settings")
      ->check(CLI::IsMember({"default", "mcu"}));
  beacon::host::FaultFlags fault_flags;
  add_fault_flags(app, fault_flags);
  if (auto code = parse_arguments(app, argc, argv)) return *code;
  return run_guarded("sextant run", [&]() -> int {
    const Problem& chosen =
        closed_loop_problem(problem.empty() && !pomdp_path.empty() ? "tabular" : problem, "run", true);
    // --profile mcu flies the image's settings; the flags do not apply.
    if (profile == "default") check_fits(chosen.capacity, o.obs_samples, o.particles, chosen.name);
    if (!chosen.closed_loop) {
      // The problem flies on a board whose world is its model: the beacon
      // world's options do not apply.
      if (!out_dir.empty()) throw UsageError("--out: the " + std::string(chosen.name) + " mission writes no plots");
      if (profile != "default" && chosen.run_model_mcu == nullptr)
        throw UsageError("--profile: the " + std::string(chosen.name) + " mission takes the planner flags");
      const beacon::host::FaultFlags& f = fault_flags;
      if (f.dropout || f.outlier || f.nan || f.stuck || f.delay || f.delay_steps) {
        throw UsageError("--dropout/--outliers/--nan/--stuck/--delay: the beacon sensor's faults; the " +
                         std::string(chosen.name) + " mission reads its model's observations unfaulted");
      }
      const ProblemInput input{scenario_path, pomdp_path};
      if (profile == "mcu") return chosen.run_model_mcu(input, o, steps > 0 ? steps : 10);
      return chosen.run_model(input, o, steps > 0 ? steps : 10);
    }
    if (!pomdp_path.empty()) throw UsageError("--pomdp: the beacon mission reads a --scenario, not a .POMDP file");
    const beacon::host::ScenarioFile sc =
        scenario_path.empty() ? beacon::host::ScenarioFile{} : beacon::host::read_scenario(scenario_path);
    const int n = steps > 0 ? steps : sc.scenario.steps;
    RunChoice choice;
    choice.profile = profile == "mcu" ? beacon::host::ProfileKind::mcu : beacon::host::ProfileKind::default_profile;
    choice.faults = beacon::host::apply_fault_flags(beacon::host::faults_from_json(sc.faults, sc.source), fault_flags);
    return run_with(sc, o, n, out_dir, choice);
  });
}

}  // namespace sextant::cli
