#pragma once
// The host simulator as one more HAL board (ArduPilot SITL): the firmware's
// mission loop runs the beacon application against it unchanged. The world (beacon_world)
// keeps the ground truth; the board hands the firmware only what the sensor
// reports, after fault injection; the firmware's commands move the truth.
//
// The closed loop is the same whether the firmware runs in this process
// (`sextant run`) or under emulation behind the link (`sextant pil`): one tick
// per cycle (the time and at most one reading), one command back.
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "sextant/base/executor.hpp"
#include "sextant/beacon/host/faults.hpp"
#include "sextant/beacon/reading_gate.hpp"
#include "sextant/beacon/scenario.hpp"
#include "sextant/firmware/mission_config.hpp"
#include "sextant/hal/hal.hpp"
#include "sextant/link/messages.hpp"
#include "sextant/sparse/planners.hpp"

namespace sextant::beacon::host {

// A sensor reading as it travels in a tick (the beacon reading's link codec).
link::ReadingBytes to_link(const SensorReading& reading);

// The HAL drivers of the simulated robot (host side: may allocate).
class SimBoard final : public hal::Sensor<BeaconReading>,
                       public hal::Actuator,
                       public hal::Clock,
                       public hal::Telemetry {
 public:
  // realtime: the clock adds the wall time spent inside the cycle to the
  // tick's simulated time, so a planning deadline expires in real time
  // (`sextant run --deadline-ms`); otherwise the clock stands still during a
  // cycle and planning ends by its iteration budget (deterministic). Either
  // way the clock reads simulated time: 0 before the first tick, the tick's
  // time between cycles, and never less than it read before.
  explicit SimBoard(bool realtime = false) : realtime_(realtime) {}

  void begin_cycle(const link::TickMsg& tick);
  // The firmware's cycle is over: the clock stands at the tick's time until
  // the next one (the host's own work between cycles is not the robot's).
  void end_cycle() { in_cycle_ = false; }
  [[nodiscard]] link::CommandMsg command() const { return command_; }

  bool poll(SensorReading& out) override;
  Status apply(std::uint32_t action) override;
  void hold() override;
  std::uint64_t now_us() const override;
  void record(const hal::StepRecord& record) override;
  void log(hal::LogLevel level, const char* message) override;

  hal::Hal<BeaconReading> hal() { return hal::Hal<BeaconReading>{*this, *this, *this, *this}; }
  std::vector<hal::StepRecord> take_records();
  std::vector<std::string> take_logs();

 private:
  bool realtime_;
  std::deque<SensorReading> pending_;
  std::uint64_t now_us_ = 0;         // the current tick's simulated time
  std::int64_t cycle_start_ns_ = 0;  // wall clock at begin_cycle (realtime only)
  bool in_cycle_ = false;            // wall time counts only inside a cycle
  mutable std::uint64_t last_read_us_ = 0;
  link::CommandMsg command_{};
  std::vector<hal::StepRecord> records_;
  std::vector<std::string> logs_;
};

// What one cycle of the firmware produced.
struct CycleOutput {
  link::CommandMsg command{};
  std::vector<hal::StepRecord> records;
  std::vector<std::string> logs;
  // In process only (the host can look inside): the belief after the cycle,
  // and the planning session's outcome and per-iteration root bounds.
  std::vector<beacon::Point2> particles;
  std::string plan_outcome;
  int plan_iterations = 0;
  int num_actions = 0;
  std::vector<std::vector<double>> iteration_ub, iteration_lb;
};

// The firmware, wherever it runs.
class FirmwareEndpoint {
 public:
  virtual ~FirmwareEndpoint() = default;
  // Starts a mission; throws std::runtime_error when the firmware refuses.
  virtual void start(std::uint64_t seed, std::uint32_t max_steps) = 0;
  virtual CycleOutput cycle(const link::TickMsg& tick) = 0;
  virtual void stop() = 0;
  // The profile it runs ({"profile", "particles", "obs_samples", "depth", "workspace_bytes"}).
  virtual nlohmann::json describe() const = 0;
  // The planner's tree pool: the most nodes in use at once since the firmware
  // started, and its capacity; nothing when the planner keeps no pool or the
  // firmware does not report it (the soak benchmark's growth check).
  struct PoolUse {
    std::size_t high_water = 0;
    std::size_t capacity = 0;
  };
  virtual std::optional<PoolUse> pool_use() const { return std::nullopt; }
};

enum class ProfileKind { default_profile, mcu };

// The mission loop in this process, on a SimBoard, with the profile's
// settings (beacon/firmware_profiles.hpp) or the caller's; planning on the
// executor's workers when one is given (the same actions, in less time).
std::unique_ptr<FirmwareEndpoint> make_in_process_firmware(const beacon::Scenario& mission, ProfileKind profile,
                                                           sparse::PlannerKind planner);
std::unique_ptr<FirmwareEndpoint> make_in_process_firmware(const beacon::Scenario& mission, ProfileKind profile,
                                                           sparse::PlannerKind planner,
                                                           const firmware::MissionConfig& config, bool realtime,
                                                           Executor* executor = nullptr);

// What the loop saw in one cycle (for progress lines, CSV and plots).
struct CycleInfo {
  int step = 0;
  const CycleOutput* output = nullptr;
  beacon::Point2 truth_before, truth_after;
  double reward = 0.0;
  bool collided = false;
  bool at_goal = false;
  double wall_s = 0.0;
};

struct LoopOptions {
  int steps = 10;
  std::uint64_t seed = 1;
  std::uint64_t period_us = 1'000'000;  // simulated time per cycle
  // The simulated clock at the first tick. A firmware that flies mission
  // after mission sees its clock keep running (hal::Clock never goes back),
  // so a caller reusing one firmware starts each mission after the last.
  std::uint64_t start_us = 0;
  FaultConfig faults{};
  std::function<void(const CycleInfo&)> on_cycle;  // optional
};

struct LoopResult {
  bool reached_goal = false;
  int collisions = 0;
  int steps = 0;
  double total_reward = 0.0;
  double planning_time_s = 0.0;       // wall time the firmware spent in its cycles
  std::vector<int> actions;           // -1: the robot held still that cycle
  std::vector<beacon::Point2> truth;  // true positions, starting position first
  std::vector<hal::StepRecord> telemetry;
  std::vector<std::string> logs;
  FaultCounts faults{};
  int holds = 0;
};

// Runs the mission: stops at the goal (the truth within goal_radius) or after `steps` cycles.
LoopResult run_closed_loop(const beacon::Scenario& mission, const LoopOptions& options, FirmwareEndpoint& firmware);

// The run/pil JSON of docs/cli.md (plus extra keys: holds, readings, faults, profile).
nlohmann::json loop_result_json(const LoopResult& result, const nlohmann::json& profile);

}  // namespace sextant::beacon::host
