// `sextant bench soak`: many missions in a row on one firmware instance, with
// the sensor's fault mix and a real planning deadline, to show that the
// firmware keeps working and that nothing grows from mission to mission.
// Each mission is the beacon mission of `sextant run` with seed S + m; the
// firmware runs in this process on the simulator's board (the same mission
// loop as every image), on a thread whose stack is painted so its high-water
// mark can be read after every mission. Reports the goal rate, collisions,
// holds and resumes, deadline overruns (cycles longer than the deadline: the
// maximum and p99), and the high-water marks of the stack, the tree pool and
// the heap (blocks the simulator left allocated after each mission).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench_stats.hpp"
#include "cli_common.hpp"
#include "fault_flags.hpp"
#include "painted_stack.hpp"
#include "plan_instructions.hpp"
#include "remote_firmware.hpp"
#include "sextant/beacon/firmware_profiles.hpp"
#include "sextant/beacon/host/scenario_file.hpp"
#include "sextant/beacon/host/sim_board.hpp"
#include "sextant/heap_count/counting_allocator.hpp"

namespace sextant::cli {
namespace {

struct SoakOptions {
  int missions = 1000;
  std::uint64_t seed = 1;
  double deadline_ms = 50.0;
  bool tick_clock = false;  // host: the board's clock is the mission's tick time alone, no real time
  std::string profile = "mcu";
  std::string planner = "adaptive";
  std::string scenario_path;
  beacon::host::FaultFlags faults;
  std::string target = "host";  // host: in process; native, aarch64, mps2-an500: the image behind the link
  std::string firmware_path;
  double timeout_s = 120.0;
  bool json = false;
  int progress_every = 50;
};

// The fault mix a soak runs unless told otherwise.
beacon::host::FaultConfig default_soak_faults() {
  beacon::host::FaultConfig f;
  f.dropout = 0.20;
  f.outlier = 0.05;
  f.stuck = 0.05;
  f.delay = 0.05;
  f.nan = 0.02;
  return f;
}

struct MissionFigures {
  std::uint64_t seed = 0;
  double total_reward = 0.0;
  bool success = false;  // the goal reached without a collision
  int collisions = 0;
  int holds = 0;
  int resumes = 0;           // cycles that acted right after a hold
  int holds_at_end = 0;      // 1 when the mission's last cycle held (its steps ran out while holding)
  int longest_hold_run = 0;  // the most cycles in a row it held
  std::size_t stack_high_water = 0;
  std::size_t pool_high_water = 0;
  long heap_blocks_left = 0;  // allocations minus deallocations over the mission
};

struct SoakTotals {
  std::vector<MissionFigures> missions;
  std::vector<double> cycle_ms;
  std::vector<std::uint64_t> plan_us;  // the firmware's planning sessions, on its planning clock
  std::size_t deadline_sessions = 0;   // of those, the ones the deadline ended
  int overruns = 0;
  beacon::host::FaultCounts faults{};
  std::size_t pool_capacity = 0;
  bool has_pool = false;
};

void add_counts(beacon::host::FaultCounts& to, const beacon::host::FaultCounts& c) {
  to.delivered += c.delivered;
  to.dropouts += c.dropouts;
  to.outliers += c.outliers;
  to.nans += c.nans;
  to.stuck += c.stuck;
  to.delayed += c.delayed;
}

// What the soak thread has done so far, for the progress lines the waiting
// thread prints.
struct Progress {
  std::atomic<int> done{0};
  std::atomic<int> successes{0};
  std::atomic<int> overruns{0};
};

// The in-process firmware the soak flies on the host target.
std::unique_ptr<beacon::host::FirmwareEndpoint> in_process_firmware(const beacon::host::ScenarioFile& sc,
                                                                    const SoakOptions& o) {
  const bool mcu = o.profile == "mcu";
  firmware::MissionConfig config = mcu ? beacon::McuFirmware::config() : beacon::DefaultFirmware::config();
  config.plan_budget_us = static_cast<std::uint64_t>(o.deadline_ms * 1000.0);
  const sparse::PlannerKind planner = *sparse::find_planner(o.planner);  // checked by --planner
  return beacon::host::make_in_process_firmware(
      sc.scenario, mcu ? beacon::host::ProfileKind::mcu : beacon::host::ProfileKind::default_profile, planner, config,
      !o.tick_clock);
}

// Flies the missions on `fw`. The deadline counts only in process: behind
// the link the images plan by their iteration budget, and the cycle's wall
// time is the emulator's.
SoakTotals soak(const beacon::host::ScenarioFile& sc, const beacon::host::FaultConfig& faults, const SoakOptions& o,
                beacon::host::FirmwareEndpoint& fw, const PaintedStackThread& thread, Progress& progress) {
  const bool in_process = o.target == "host";
  SoakTotals totals;
  std::uint64_t clock_us = 0;  // the robot's clock runs on from mission to mission
  heap_count::arm();
  std::vector<std::uint64_t> mission_plan_us;
  std::size_t mission_deadlines = 0;
  for (int m = 0; m < o.missions; ++m) {
    MissionFigures fig;
    // Room for every cycle's plan time, taken before the mission's heap count starts.
    mission_plan_us.clear();
    mission_plan_us.reserve(static_cast<std::size_t>(sc.scenario.steps));
    const std::size_t alloc0 = heap_count::allocations();
    const std::size_t free0 = heap_count::deallocations();
    {
      beacon::host::LoopOptions lo;
      lo.steps = sc.scenario.steps;
      lo.seed = o.seed + static_cast<std::uint64_t>(m);
      lo.faults = faults;
      lo.start_us = clock_us;
      lo.on_cycle = [&](const beacon::host::CycleInfo& c) {
        const double ms = c.wall_s * 1000.0;
        totals.cycle_ms.push_back(ms);
        if (in_process && !o.tick_clock && ms > o.deadline_ms) ++totals.overruns;
      };
      const beacon::host::LoopResult r = beacon::host::run_closed_loop(sc.scenario, lo, fw);
      clock_us += static_cast<std::uint64_t>(lo.steps + 1) * lo.period_us;
      fig.seed = lo.seed;
      fig.total_reward = r.total_reward;
      fig.success = r.reached_goal && r.collisions == 0;
      fig.collisions = r.collisions;
      fig.holds = r.holds;
      for (std::size_t k = 1; k < r.actions.size(); ++k) {
        if (r.actions[k - 1] < 0 && r.actions[k] >= 0) ++fig.resumes;
      }
      fig.holds_at_end = !r.actions.empty() && r.actions.back() < 0 ? 1 : 0;
      int run = 0;
      for (int a : r.actions) {
        run = a < 0 ? run + 1 : 0;
        fig.longest_hold_run = std::max(fig.longest_hold_run, run);
      }
      add_counts(totals.faults, r.faults);
      mission_deadlines = deadline_sessions(r.telemetry);
      for (const hal::StepRecord& rec : r.telemetry) {
        if (rec.mode == hal::LoopMode::acting && mission_plan_us.size() < mission_plan_us.capacity()) {
          mission_plan_us.push_back(rec.plan_time_us);
        }
      }
    }
    const std::size_t alloc1 = heap_count::allocations();
    const std::size_t free1 = heap_count::deallocations();
    totals.plan_us.insert(totals.plan_us.end(), mission_plan_us.begin(), mission_plan_us.end());
    totals.deadline_sessions += mission_deadlines;
    fig.heap_blocks_left = static_cast<long>(alloc1 - alloc0) - static_cast<long>(free1 - free0);
    fig.stack_high_water = thread.high_water();
    if (const auto pool = fw.pool_use()) {
      totals.has_pool = true;
      totals.pool_capacity = pool->capacity;
      fig.pool_high_water = pool->high_water;
    }
    totals.missions.push_back(fig);
    progress.successes.fetch_add(fig.success ? 1 : 0, std::memory_order_relaxed);
    progress.overruns.store(totals.overruns, std::memory_order_relaxed);
    progress.done.store(m + 1, std::memory_order_release);
  }
  heap_count::disarm();
  return totals;
}

nlohmann::json report(const SoakTotals& t, const SoakOptions& o, const beacon::host::FaultConfig& faults) {
  int successes = 0, collisions = 0, holds = 0, resumes = 0, missions_with_holds = 0, holding_at_end = 0;
  int longest_hold_run = 0;
  long heap_left_max = 0;
  for (const auto& f : t.missions) {
    successes += f.success ? 1 : 0;
    collisions += f.collisions;
    holds += f.holds;
    resumes += f.resumes;
    holding_at_end += f.holds_at_end;
    longest_hold_run = std::max(longest_hold_run, f.longest_hold_run);
    missions_with_holds += f.holds > 0 ? 1 : 0;
    heap_left_max = std::max(heap_left_max, f.heap_blocks_left);
  }
  const MissionFigures& first = t.missions.front();
  const MissionFigures& last = t.missions.back();
  double cycle_max = 0.0;
  for (double ms : t.cycle_ms) cycle_max = std::max(cycle_max, ms);
  nlohmann::json j;
  j["missions"] = o.missions;
  j["first_seed"] = o.seed;
  j["profile"] = o.profile;
  j["planner"] = o.planner;
  j["target"] = o.target;
  j["deadline_ms"] = o.target == "host" && !o.tick_clock ? nlohmann::json(o.deadline_ms) : nlohmann::json(nullptr);
  j["clock"] = o.target != "host" ? "the image's" : (o.tick_clock ? "tick time" : "tick time and real time in a cycle");
  j["fault_mix"] = beacon::host::faults_to_json(faults);
  j["faults_injected"] = beacon::host::to_json(t.faults);
  j["goal_without_collision"] = successes;
  j["collisions"] = collisions;
  j["holds"] = holds;
  j["missions_with_holds"] = missions_with_holds;
  j["resumes_after_hold"] = resumes;
  j["missions_ended_holding"] = holding_at_end;
  j["longest_hold_run"] = longest_hold_run;
  j["cycles"] = t.cycle_ms.size();
  j["cycle_ms"] = {{"median", median(t.cycle_ms)}, {"p99", quantile(t.cycle_ms, 0.99)}, {"max", cycle_max}};
  j["plan_time_us"] = plan_time_json(t.plan_us, t.deadline_sessions);
  // qemu -icount: the M7 image's planning clock counts instructions (remote_firmware.hpp).
  if (o.target == "mps2-an500") j["instructions_per_plan"] = instructions_json(t.plan_us);
  if (o.target == "host") {
    j["deadline_overruns"] = t.overruns;
    j["stack_high_water_bytes"] = {{"after_first_mission", first.stack_high_water},
                                   {"after_last_mission", last.stack_high_water},
                                   {"stack_bytes", 0}};
  }
  if (t.has_pool) {
    j["pool_high_water_nodes"] = {{"after_first_mission", first.pool_high_water},
                                  {"after_last_mission", last.pool_high_water},
                                  {"capacity", t.pool_capacity}};
  }
  j["heap_blocks_left_after_a_mission_max"] = heap_left_max;
  nlohmann::json per = nlohmann::json::array();
  for (const auto& f : t.missions) {
    per.push_back({{"seed", f.seed},
                   {"goal_without_collision", f.success},
                   {"collisions", f.collisions},
                   {"total_reward", f.total_reward},
                   {"holds", f.holds},
                   {"stack_high_water_bytes", f.stack_high_water},
                   {"pool_high_water_nodes", f.pool_high_water},
                   {"heap_blocks_left", f.heap_blocks_left}});
  }
  j["per_mission"] = per;
  j["machine_note"] = o.target == "host" ? "wall-clock figures are this machine's; the deadline is real time"
                                         : "wall-clock figures are this machine's, through the emulator";
  return j;
}

// The M7 image's report at exit, "mps2-an500: stack used N of M bytes"
// (firmware/boards/mps2_an500/no_heap.cpp): N and M.
std::optional<std::pair<std::size_t, std::size_t>> image_stack_report(const std::string& text) {
  const std::string key = "stack used ";
  const std::size_t at = text.rfind(key);
  if (at == std::string::npos) return std::nullopt;
  unsigned long used = 0, reserve = 0;
  if (std::sscanf(text.c_str() + at + key.size(), "%lu of %lu", &used, &reserve) != 2) return std::nullopt;
  return std::make_pair(static_cast<std::size_t>(used), static_cast<std::size_t>(reserve));
}

}  // namespace

int bench_soak(int argc, char** argv) {
  CLI::App app{
      "Soak: many beacon missions in a row on one in-process firmware, with the sensor's fault mix\n"
      "(default 20% dropouts, 5% outliers, 5% stuck, 5% delayed, 2% NaN; the fault flags change it)\n"
      "and a real planning deadline. Reports goal rate, collisions, holds and resumes, deadline\n"
      "overruns (max, p99), and whether the stack, the tree pool or the heap grow between missions.",
      "bench soak"};
  SoakOptions o;
  app.add_option("--missions", o.missions, "missions to fly (default 1000)")->check(CLI::Range(1, 1000000));
  app.add_option("--seed", o.seed, "the first mission's seed; mission m uses seed + m")->check(seed_value());
  app.add_option("--deadline-ms", o.deadline_ms, "planning deadline per cycle, real time (default 50)")
      ->check(finite_range(0.1, 60000.0));
  app.add_option("--profile", o.profile, "mcu (default: the firmware images' settings) or default")
      ->check(CLI::IsMember({"default", "mcu"}));
  app.add_option("--planner", o.planner, "adaptive (default) or full")->check(CLI::IsMember({"adaptive", "full"}));
  app.add_option("--scenario", o.scenario_path, "beacon scenario file (JSON); default: the built-in one");
  app.add_option("--progress-every", o.progress_every, "a progress line on stderr every this many missions (0: none)")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--target", o.target,
                 "host (default: the firmware in this process) or native, aarch64, mps2-an500 (the image behind the "
                 "link, kept running from mission to mission)")
      ->check(CLI::IsMember({"host", "native", "aarch64", "mps2-an500"}));
  app.add_option("--firmware", o.firmware_path, "the image for --target (default: the README build's)");
  app.add_option("--timeout", o.timeout_s, "seconds to wait for each answer of the image")
      ->check(finite_range(1.0, 3600.0));
  add_fault_flags(app, o.faults);
  app.add_flag("--tick-clock", o.tick_clock,
               "--target host: the board's clock is the mission's tick time alone (no real time: the planner runs "
               "to its iteration budget, as the images do), for comparisons that must not depend on this "
               "machine's speed");
  app.add_flag("--json", o.json, "one JSON object on stdout");
  if (auto code = parse_arguments(app, argc, argv)) return *code;
  return run_guarded("sextant bench soak", [&]() -> int {
    const beacon::host::ScenarioFile sc =
        o.scenario_path.empty() ? beacon::host::ScenarioFile{} : beacon::host::read_scenario(o.scenario_path);
    // The scenario's own faults count only when it has any; otherwise the soak's mix.
    beacon::host::FaultConfig base = default_soak_faults();
    if (!sc.faults.is_null() && !sc.faults.empty()) base = beacon::host::faults_from_json(sc.faults, sc.source);
    const beacon::host::FaultConfig faults = beacon::host::apply_fault_flags(base, o.faults);

    const bool in_process = o.target == "host";
    if (o.tick_clock && (!in_process || app.count("--deadline-ms") > 0))
      throw UsageError("--tick-clock: only --target host, and without --deadline-ms (no real time, no deadline)");
    if (!in_process) {
      // The images fly what they were built with: the mcu profile's adaptive
      // planner, by its iteration budget.
      if (app.count("--deadline-ms") > 0)
        throw UsageError("--deadline-ms: only --target host; the images plan by their iteration budget");
      if (o.profile != "mcu") throw UsageError("--profile: the images run the mcu profile");
      if (o.planner != "adaptive") throw UsageError("--planner: the images run the adaptive planner");
    }
    std::unique_ptr<beacon::host::FirmwareEndpoint> fw;
    RemoteFirmware* remote = nullptr;
    if (in_process) {
      fw = in_process_firmware(sc, o);
    } else {
      RemoteOptions ro;
      ro.timeout_s = o.timeout_s;
      ro.keep_alive = true;
      ro.capture_stderr = o.target == "mps2-an500";
      const std::filesystem::path image = firmware_image(o.target, o.firmware_path);
      auto r =
          std::make_unique<RemoteFirmware>(emulator_command(o.target, image), o.target, mission_for_images(sc), ro);
      remote = r.get();
      fw = std::move(r);
    }

    PaintedStackThread thread(std::size_t{8} << 20);
    SoakTotals totals;
    Progress progress;
    int reported = 0;
    const auto report_progress = [&] {
      const int done = progress.done.load(std::memory_order_acquire);
      if (o.progress_every <= 0 || done == reported) return;
      if (done / o.progress_every == reported / o.progress_every && done != o.missions) return;
      reported = done;
      std::fprintf(stderr, "soak: %d/%d missions, %d reached the goal without collision", done, o.missions,
                   progress.successes.load());
      if (in_process) std::fprintf(stderr, ", %d overruns", progress.overruns.load());
      std::fprintf(stderr, "\n");
    };
    thread.run([&] { totals = soak(sc, faults, o, *fw, thread, progress); }, report_progress);
    nlohmann::json j = report(totals, o, faults);
    if (in_process) {
      j["stack_high_water_bytes"]["stack_bytes"] = thread.size();
    } else {
      remote->shutdown();
      j["firmware"] = remote->describe();
      if (const auto stack = image_stack_report(remote->child_stderr())) {
        j["image_stack_used_bytes"] = {{"after_last_mission", stack->first}, {"reserve", stack->second}};
      }
    }
    if (o.json) {
      print_json(j);
      return kExitOk;
    }
    std::printf("soak: %d missions (seeds %llu..%llu) on %s, %s profile, %s planner", o.missions,
                static_cast<unsigned long long>(o.seed), static_cast<unsigned long long>(o.seed + o.missions - 1),
                o.target.c_str(), o.profile.c_str(), o.planner.c_str());
    if (in_process && o.tick_clock) {
      std::printf(", on tick time by the iteration budget\n");
    } else if (in_process) {
      std::printf(", deadline %.1f ms\n", o.deadline_ms);
    } else {
      std::printf(", by the images' iteration budget\n");
    }
    std::printf("  goal without collision  %d/%d\n", j["goal_without_collision"].get<int>(), o.missions);
    std::printf("  collisions              %d\n", j["collisions"].get<int>());
    std::printf(
        "  holds                   %d (in %d missions); resumed %d times, %d missions ended holding; longest %d "
        "cycles\n",
        j["holds"].get<int>(), j["missions_with_holds"].get<int>(), j["resumes_after_hold"].get<int>(),
        j["missions_ended_holding"].get<int>(), j["longest_hold_run"].get<int>());
    std::printf("  cycles                  %zu: median %.3f ms, p99 %.3f ms, max %.3f ms", totals.cycle_ms.size(),
                j["cycle_ms"]["median"].get<double>(), j["cycle_ms"]["p99"].get<double>(),
                j["cycle_ms"]["max"].get<double>());
    if (in_process) {
      std::printf("; overruns %d\n", totals.overruns);
      std::printf("  stack high-water        %zu bytes after the first mission, %zu after the last\n",
                  j["stack_high_water_bytes"]["after_first_mission"].get<std::size_t>(),
                  j["stack_high_water_bytes"]["after_last_mission"].get<std::size_t>());
    } else {
      std::printf(" (wall clock, emulated)\n");
    }
    if (j.contains("image_stack_used_bytes")) {
      std::printf("  image stack used        %zu of %zu bytes after the last mission\n",
                  j["image_stack_used_bytes"]["after_last_mission"].get<std::size_t>(),
                  j["image_stack_used_bytes"]["reserve"].get<std::size_t>());
    }
    if (j.contains("pool_high_water_nodes")) {
      std::printf("  pool high-water         %zu nodes after the first mission, %zu after the last (capacity %zu)\n",
                  j["pool_high_water_nodes"]["after_first_mission"].get<std::size_t>(),
                  j["pool_high_water_nodes"]["after_last_mission"].get<std::size_t>(),
                  j["pool_high_water_nodes"]["capacity"].get<std::size_t>());
    }
    std::printf("  heap blocks left after a mission: at most %ld\n",
                j["heap_blocks_left_after_a_mission_max"].get<long>());
    return kExitOk;
  });
}

}  // namespace sextant::cli
