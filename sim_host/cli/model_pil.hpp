#pragma once
// `sextant pil` for a problem without a simulator of its own: the world is
// the model, on the host, exactly as `sextant run` flies it in process
// (model_run.hpp): firmware::ModelWorldBoard moves the true state by the
// model's step with the world's own random stream, samples the sensor's
// observation and scores the model's reward. What differs is where the
// mission loop runs: in the application's firmware image behind the link.
// Each cycle the board's reading travels in the tick as the bytes of the
// adapter's codec, and the image's command drives the board's actuator. The
// same seed then gives the actions of `sextant run --problem NAME --profile
// mcu` (the image's settings).
#include <cstdio>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "cli_common.hpp"
#include "model_run.hpp"
#include "pil_options.hpp"
#include "plan_instructions.hpp"
#include "remote_firmware.hpp"
#include "sextant/firmware/model_world.hpp"
#include "sextant/firmware/profile.hpp"
#include "sextant/link/messages.hpp"
#include "sextant/sparse/adaptive_planner.hpp"

namespace sextant::cli {

// Firmware: the application's firmware profile the image runs (its adapter
// is the codec of the readings). `application`: the name the application
// registered for the images, which the image's hello_ack must carry.
template <firmware::FirmwareProfile Firmware>
int pil_model_mission(const std::string& problem, const std::string& application,
                      const typename Firmware::Adapter::Model& model,
                      const typename Firmware::Adapter::Model::State& truth, const PilOptions& o) {
  using Adapter = typename Firmware::Adapter;
  using Model = typename Adapter::Model;
  using Reading = typename Adapter::Reading;
  static_assert(std::is_same_v<Reading, typename Model::Observation>,
                "the model-world board delivers the model's observation as the reading");
  static_assert(sizeof(Reading) <= link::kMaxReadingBytes, "a reading must fit a tick");

  const std::filesystem::path image = firmware_image(o.target, o.firmware_path, application);
  RemoteOptions remote_options;
  remote_options.timeout_s = o.timeout_s;
  remote_options.plan_budget_us = o.plan_budget_us;
  remote_options.application = application;
  RemoteFirmware remote(emulator_command(o.target, image), o.target, {}, remote_options);

  firmware::ModelWorldBoard<Model> board(model, truth, o.seed);
  std::vector<int> actions;
  std::vector<hal::StepRecord> telemetry;
  std::vector<std::string> logs;
  double total = 0.0, discounted = 0.0, discount = 1.0;
  remote.start(o.seed, static_cast<std::uint32_t>(o.steps));
  for (int k = 0; k < o.steps; ++k) {
    link::TickMsg tick;
    tick.step = static_cast<std::uint32_t>(k);
    tick.time_us = board.now_us();
    hal::Reading<Reading> reading;
    if (board.poll(reading)) {
      tick.has_reading = true;
      tick.reading.size = static_cast<std::uint8_t>(Adapter::encode_reading(reading.value, tick.reading.bytes));
      tick.reading.timestamp_us = reading.timestamp_us;
      tick.reading.valid = reading.valid;
    }
    beacon::host::CycleOutput out = remote.cycle(tick);
    telemetry.insert(telemetry.end(), out.records.begin(), out.records.end());
    logs.insert(logs.end(), out.logs.begin(), out.logs.end());
    if (out.command.acted) {
      if (board.apply(out.command.action) != Status::ok) {
        throw std::runtime_error("pil: the firmware commanded action " + std::to_string(out.command.action) +
                                 ", beyond the " + problem + " model's " + std::to_string(model.num_actions()));
      }
    } else {
      board.hold();
    }
    const auto w = board.advance();
    actions.push_back(w.acted ? w.action : -1);
    total += w.reward;
    discounted += discount * w.reward;
    discount *= model.discount();
    const std::uint64_t plan_us = out.records.empty() ? 0 : out.records.back().plan_time_us;
    std::fprintf(stderr, "step %d/%d: %s %d, reward %.3f, firmware planning %llu us\n", k + 1, o.steps,
                 w.acted ? "action" : "held", w.action, w.reward, static_cast<unsigned long long>(plan_us));
    if constexpr (requires { model.terminal(w.truth); }) {
      if (model.terminal(w.truth)) break;
    }
  }
  remote.stop();
  for (const std::string& line : logs) std::fprintf(stderr, "firmware: %s\n", line.c_str());

  const std::vector<std::uint64_t> plan_us = plan_times_us(telemetry);
  double planning_s = 0.0;
  for (const std::uint64_t t : plan_us) planning_s += static_cast<double>(t) * 1e-6;
  const std::uint32_t rejected = telemetry.empty() ? 0 : telemetry.back().readings_rejected;
  const nlohmann::json fw = remote.describe();
  const char* planner = firmware_planner_name<Firmware>();
  const bool icount = o.target == "mps2-an500";  // qemu -icount: the board timer counts instructions
  if (o.json) {
    nlohmann::json j;
    j["problem"] = problem;
    j["planner"] = planner;
    j["steps"] = static_cast<int>(actions.size());
    j["actions"] = actions;
    j["total_reward"] = total;
    j["discounted_return"] = discounted;
    j["planning_time_s"] = planning_s;
    j["holds"] = board.holds();
    j["readings_rejected"] = rejected;
    j["memory_bytes"] = fw["workspace_bytes"];
    j["threads"] = nullptr;  // the image's own worker count (SEXTANT_THREADS)
    j["firmware"] = fw;
    j["plan_time_us"] = plan_time_json(plan_us, deadline_sessions(telemetry));
    if (icount) j["instructions_per_plan"] = instructions_json(plan_us);
    print_json(j);
  } else {
    std::printf(
        "target %s: %s: %zu steps; total reward %.3f (discounted %.3f); firmware planning time %.3f s (%s "
        "planner, %s profile)\n",
        o.target.c_str(), problem.c_str(), actions.size(), total, discounted, planning_s, planner,
        fw["profile"].get<std::string>().c_str());
    if (icount) {
      const nlohmann::json ins = instructions_json(plan_us);
      std::printf("instructions per planning session: median %.0f, max %.0f (budget %llu)\n",
                  ins["median"].get<double>(), ins["max"].get<double>(),
                  static_cast<unsigned long long>(kInstructionBudget));
    }
  }
  return kExitOk;
}

}  // namespace sextant::cli
