// sextant pil: the closed-loop mission with the firmware running under
// emulation (processor in the loop). The host simulator keeps the world and
// feeds the firmware readings over the link (firmware/include/sextant/link);
// the firmware answers each tick with a command and its telemetry.
//   --target mps2-an500: the Cortex-M7 image under qemu-system-arm, its UART0
//                        on qemu's stdio (the link), semihosting on stderr;
//   --target aarch64:    the Linux executable under qemu-aarch64, stdin/stdout;
//   --target native:     the host build of the Linux executable, no emulator
//                        (a quick check of the link path).
// Before the hello, the scenario's mission is uploaded over the link
// (link/mission_upload.hpp); the firmware flies it from that hello on.
// A problem whose world is its model (--problem tiger) flies its own
// application's image on that world instead (model_pil.hpp).
// Same JSON as `sextant run` (docs/cli.md), plus the firmware's planning
// times from its telemetry, and on mps2-an500 (qemu -icount) the
// instructions per planning session (plan_instructions.hpp).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "fault_flags.hpp"
#include "plan_instructions.hpp"
#include "problems.hpp"
#include "remote_firmware.hpp"
#include "sextant/beacon/host/faults.hpp"
#include "sextant/beacon/host/scenario_file.hpp"
#include "sextant/beacon/host/sim_board.hpp"

namespace sextant::cli {

int cmd_pil(int argc, char** argv) {
  CLI::App app{"The mission with the firmware under emulation (processor in the loop)", "sextant pil"};
  std::string target;
  std::string firmware_path;
  std::string scenario_path;
  int steps = 0;
  std::uint64_t seed = 1;
  bool json = false;
  double timeout_s = 120.0;
  beacon::host::FaultFlags fault_flags;
  app.add_option("--target", target, "where the firmware runs")
      ->required()
      ->check(CLI::IsMember({"mps2-an500", "aarch64", "native"}));
  app.add_option("--firmware", firmware_path, "the cross-built image or executable (default: the README build's)");
  std::string problem;
  add_problem_option(app, problem);
  app.add_option("--scenario", scenario_path, "scenario file (JSON; default: the built-in mission)");
  app.add_option("--steps", steps, "cycles at most (default: the scenario's steps)")->check(CLI::Range(1, 100000));
  app.add_option("--seed", seed, "random seed, an integer in [0, 2^64 - 1]")->check(seed_value());
  app.add_option("--timeout", timeout_s, "seconds to wait for each answer of the firmware")
      ->check(finite_range(1.0, 3600.0));
  double deadline_ms = 0.0;
  app.add_option("--deadline-ms", deadline_ms,
                 "planning deadline per cycle on the image's own clock (ms, [0, 1e9]; 0: the image's profile's own)")
      ->check(finite_range(0.0, 1e9));
  app.add_flag("--json", json, "print one JSON object");
  add_fault_flags(app, fault_flags);
  if (const std::optional<int> code = parse_arguments(app, argc, argv)) return *code;

  return run_guarded("pil", [&]() -> int {
    const Problem& chosen = closed_loop_problem(problem, "pil", false, true);
    // Whole microseconds on the image's clock; a positive deadline below 1 us is 1 us.
    const std::uint64_t plan_budget_us =
        deadline_ms > 0.0 ? std::max<std::uint64_t>(1, std::llround(deadline_ms * 1000.0)) : 0;
    if (!chosen.closed_loop) {
      // The problem's image flies on a world that is its model (model_pil.hpp).
      const beacon::host::FaultFlags& f = fault_flags;
      if (f.dropout || f.outlier || f.nan || f.stuck || f.delay || f.delay_steps) {
        throw UsageError("--dropout/--outliers/--nan/--stuck/--delay: the beacon sensor's faults; the " +
                         std::string(chosen.name) + " mission reads its model's observations unfaulted");
      }
      PilOptions po;
      po.target = target;
      po.firmware_path = firmware_path;
      po.steps = steps > 0 ? steps : 10;
      po.seed = seed;
      po.timeout_s = timeout_s;
      po.plan_budget_us = plan_budget_us;
      po.json = json;
      return chosen.pil_model(ProblemInput{scenario_path, ""}, po);
    }
    beacon::host::ScenarioFile file;
    if (!scenario_path.empty()) file = beacon::host::read_scenario(scenario_path);
    std::vector<std::uint8_t> mission = mission_for_images(file);
    beacon::host::LoopOptions options;
    options.seed = seed;
    options.steps = steps > 0 ? steps : file.scenario.steps;
    options.faults =
        beacon::host::apply_fault_flags(beacon::host::faults_from_json(file.faults, file.source), fault_flags);
    const std::filesystem::path firmware = firmware_image(target, firmware_path);
    RemoteOptions remote_options;
    remote_options.timeout_s = timeout_s;
    remote_options.plan_budget_us = plan_budget_us;
    RemoteFirmware remote(emulator_command(target, firmware), target, std::move(mission), remote_options);
    const beacon::host::LoopResult result = beacon::host::run_closed_loop(file.scenario, options, remote);
    nlohmann::json out = beacon::host::loop_result_json(result, remote.describe());
    const std::vector<std::uint64_t> plan_us = plan_times_us(result.telemetry);
    out["plan_time_us"] = plan_time_json(plan_us, deadline_sessions(result.telemetry));
    const bool icount = target == "mps2-an500";  // qemu -icount: the board timer counts instructions
    if (icount) out["instructions_per_plan"] = instructions_json(plan_us);
    for (const std::string& line : result.logs) std::fprintf(stderr, "firmware: %s\n", line.c_str());
    if (json) {
      print_json(out);
    } else {
      std::printf("target %s: %s in %d steps, %d collisions, total reward %.3f, %d holds\n", target.c_str(),
                  result.reached_goal ? "reached the goal" : "did not reach the goal", result.steps, result.collisions,
                  result.total_reward, result.holds);
      if (icount) {
        const nlohmann::json& ins = out["instructions_per_plan"];
        std::printf("instructions per planning session: median %.0f, max %.0f (budget %llu)\n",
                    ins["median"].get<double>(), ins["max"].get<double>(),
                    static_cast<unsigned long long>(kInstructionBudget));
      }
    }
    return kExitOk;
  });
}

}  // namespace sextant::cli
