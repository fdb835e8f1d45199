#include "sextant/beacon/host/sim_board.hpp"

#include <chrono>
#include <optional>
#include <stdexcept>
#include <utility>

#include "sextant/beacon/beacon_model.hpp"
#include "sextant/beacon/firmware_profiles.hpp"
#include "sextant/beacon/host/world.hpp"
#include "sextant/firmware/link_board.hpp"
#include "sextant/firmware/mission_loop.hpp"
#include "sextant/sparse/planners.hpp"
#include "sextant/sparse/workers.hpp"

namespace sextant::beacon::host {

namespace {
std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

std::uint64_t SimBoard::now_us() const {
  std::uint64_t t = now_us_;
  if (realtime_ && in_cycle_) t += static_cast<std::uint64_t>((steady_ns() - cycle_start_ns_) / 1000);
  // hal::Clock never decreases: a cycle that overran its period must not
  // make the next tick's time read as a step back.
  if (t < last_read_us_) t = last_read_us_;
  last_read_us_ = t;
  return t;
}

void SimBoard::begin_cycle(const link::TickMsg& tick) {
  now_us_ = tick.time_us;
  cycle_start_ns_ = steady_ns();
  in_cycle_ = true;
  pending_.clear();
  if (tick.has_reading) pending_.push_back(firmware::reading_from_link<BeaconReading, MissionAdapter>(tick.reading));
  command_ = link::CommandMsg{tick.step, false, 0};
}

bool SimBoard::poll(SensorReading& out) {
  if (pending_.empty()) return false;
  out = pending_.front();
  pending_.pop_front();
  return true;
}

Status SimBoard::apply(std::uint32_t action) {
  if (action >= kMaxActions) return Status::invalid_argument;
  command_.acted = true;
  command_.action = action;
  return Status::ok;
}

void SimBoard::hold() {
  command_.acted = false;
  command_.action = 0;
}

void SimBoard::record(const hal::StepRecord& record) { records_.push_back(record); }
void SimBoard::log(hal::LogLevel, const char* message) { logs_.emplace_back(message); }

std::vector<hal::StepRecord> SimBoard::take_records() { return std::exchange(records_, {}); }
std::vector<std::string> SimBoard::take_logs() { return std::exchange(logs_, {}); }

namespace {

template <typename Firmware, typename Planner>
class InProcessFirmware final : public FirmwareEndpoint {
 public:
  using App = firmware::MissionLoop<MissionAdapter, Planner, Firmware::kMaxFilterParticles>;

  InProcessFirmware(const beacon::Scenario& mission, const firmware::MissionConfig& config, bool realtime,
                    Executor* executor)
      : config_(config), adapter_(mission), board_(realtime), planner_(std::make_unique<Planner>()) {
    app_ = std::make_unique<App>(adapter_, config_, *planner_, board_.hal());
    if constexpr (sparse::WorkersOf<Planner>::kHas) {
      if (executor != nullptr) {
        workers_ = std::make_unique<Workers>();
        if (workers_->attach(*executor)) {
          app_->use_workers(&workers_->workers);
          threads_ = executor->workers();
        } else {
          workers_.reset();
        }
      }
    }
  }

  void start(std::uint64_t seed, std::uint32_t) override {
    if (app_->start(seed) != Status::ok) throw std::runtime_error("the mission application refused its settings");
  }
  CycleOutput cycle(const link::TickMsg& tick) override {
    board_.begin_cycle(tick);
    (void)app_->cycle();
    board_.end_cycle();
    CycleOutput out;
    out.command = board_.command();
    out.records = board_.take_records();
    out.logs = board_.take_logs();
    for (const beacon::Point2& x : app_->belief().states()) out.particles.push_back(x);
    const auto& plan = app_->last_plan();
    out.plan_outcome = sparse::to_string(plan.outcome);
    out.plan_iterations = plan.iterations;
    out.num_actions = plan.num_actions;
    if constexpr (requires { planner_->iterations(); }) {
      for (const auto& it : planner_->iterations()) {
        out.iteration_ub.emplace_back(it.ub, it.ub + plan.num_actions);
        out.iteration_lb.emplace_back(it.lb, it.lb + plan.num_actions);
      }
    } else if constexpr (requires { planner_->stats(); }) {  // focused: its final bounds
      out.iteration_ub.emplace_back(plan.ub, plan.ub + plan.num_actions);
      out.iteration_lb.emplace_back(plan.lb, plan.lb + plan.num_actions);
    } else {
      out.iteration_ub.emplace_back(plan.q, plan.q + plan.num_actions);
      out.iteration_lb.emplace_back(plan.q, plan.q + plan.num_actions);
    }
    return out;
  }
  void stop() override {}
  std::optional<PoolUse> pool_use() const override {
    if constexpr (requires { planner_->pool_high_water(); }) {
      return PoolUse{planner_->pool_high_water(), Planner::kPoolCapacity};
    } else {
      return std::nullopt;
    }
  }
  nlohmann::json describe() const override {
    return {{"profile", Firmware::kName},
            {"planner", Planner::kName},
            {"particles", config_.filter_particles},
            {"obs_samples", config_.planner.obs_samples},
            {"depth", config_.planner.depth},
            {"workspace_bytes", sizeof(Planner) + sizeof(App)},
            {"threads", threads_},
            {"where", "in process"}};
  }

 private:
  firmware::MissionConfig config_;
  MissionAdapter adapter_;
  SimBoard board_;
  std::unique_ptr<Planner> planner_;  // the default profile's pool is ~14 MB: not on the stack
  std::unique_ptr<App> app_;
  using Workers = sparse::InlineWorkers<Planner, kMaxExecutorWorkers>;
  std::unique_ptr<Workers> workers_;  // the planner's workers on the executor (none: serial)
  std::size_t threads_ = 1;
};

template <typename Firmware>
std::unique_ptr<FirmwareEndpoint> make_for(const beacon::Scenario& mission, sparse::PlannerKind planner,
                                           const firmware::MissionConfig& config, bool realtime, Executor* executor) {
  return sparse::with_planner<beacon::BeaconModel, typename Firmware::Profile>(
      planner, [&]<typename Planner>() -> std::unique_ptr<FirmwareEndpoint> {
        return std::make_unique<InProcessFirmware<Firmware, Planner>>(mission, config, realtime, executor);
      });
}

// What the sensor reports at the true position `x` (before faults).
SensorReading clean_reading(const beacon::BeaconModel& model, beacon::Point2 truth, beacon::Point2 z, std::uint64_t t) {
  double distance = 0.0;
  SensorReading r;
  r.value.beacon = static_cast<std::uint32_t>(model.nearest_beacon(truth, distance));
  r.value.measurement = {z.x, z.y};
  r.timestamp_us = t;
  r.valid = true;
  return r;
}

}  // namespace

link::ReadingBytes to_link(const SensorReading& r) {
  link::ReadingBytes raw;
  raw.size = static_cast<std::uint8_t>(encode_reading(r.value, raw.bytes));
  raw.timestamp_us = r.timestamp_us;
  raw.valid = r.valid;
  return raw;
}

std::unique_ptr<FirmwareEndpoint> make_in_process_firmware(const beacon::Scenario& mission, ProfileKind profile,
                                                           sparse::PlannerKind planner) {
  if (profile == ProfileKind::mcu)
    return make_for<beacon::McuFirmware>(mission, planner, beacon::McuFirmware::config(), false, nullptr);
  return make_for<beacon::DefaultFirmware>(mission, planner, beacon::DefaultFirmware::config(), false, nullptr);
}

std::unique_ptr<FirmwareEndpoint> make_in_process_firmware(const beacon::Scenario& mission, ProfileKind profile,
                                                           sparse::PlannerKind planner,
                                                           const firmware::MissionConfig& config, bool realtime,
                                                           Executor* executor) {
  if (profile == ProfileKind::mcu) return make_for<beacon::McuFirmware>(mission, planner, config, realtime, executor);
  return make_for<beacon::DefaultFirmware>(mission, planner, config, realtime, executor);
}

LoopResult run_closed_loop(const beacon::Scenario& mission, const LoopOptions& options, FirmwareEndpoint& firmware) {
  LoopResult result;
  BeaconWorld world(mission, options.seed);
  const beacon::BeaconModel model(mission.model);
  FaultInjector faults(options.faults, options.seed);
  firmware.start(options.seed, static_cast<std::uint32_t>(options.steps));
  result.truth.push_back(world.position());

  std::optional<SensorReading> clean;  // the reading taken after the last cycle's motion
  for (int k = 0; k < options.steps; ++k) {
    const std::uint64_t now = options.start_us + static_cast<std::uint64_t>(k) * options.period_us;
    link::TickMsg tick;
    tick.step = static_cast<std::uint32_t>(k);
    tick.time_us = now;
    if (clean) {
      const std::optional<SensorReading> delivered = faults.inject(tick.step, *clean);
      if (delivered) {
        tick.has_reading = true;
        tick.reading = to_link(*delivered);
      }
    }
    const auto t0 = std::chrono::steady_clock::now();
    CycleOutput out = firmware.cycle(tick);
    const double cycle_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.planning_time_s += cycle_s;
    for (hal::StepRecord& r : out.records) result.telemetry.push_back(r);
    for (std::string& line : out.logs) result.logs.push_back("step " + std::to_string(k) + ": " + line);
    ++result.steps;

    const std::uint64_t next = now + options.period_us;  // the motion takes one period
    CycleInfo info;
    info.step = k;
    info.output = &out;
    info.truth_before = world.position();
    info.wall_s = cycle_s;
    if (out.command.acted) {
      if (out.command.action >= static_cast<std::uint32_t>(model.num_actions())) {
        throw std::runtime_error("firmware commanded action " + std::to_string(out.command.action) +
                                 ", beyond the mission's " + std::to_string(model.num_actions()) + " actions");
      }
      const WorldStep ws = world.apply(static_cast<int>(out.command.action));
      info.reward = ws.reward;
      info.collided = ws.collided;
      result.total_reward += ws.reward;
      if (ws.collided) ++result.collisions;
      result.actions.push_back(static_cast<int>(out.command.action));
      clean = clean_reading(model, ws.position, ws.reading, next);
    } else {
      // Held still: the truth stays; the sensor still reads (own stream).
      ++result.holds;
      result.actions.push_back(-1);
      const RandomStream sensor(options.seed, child_key(0x401Dull, tick.step, 0), Purpose::world);
      const beacon::Point2 z = model.sample_observation(world.position(), 0, sensor, 0);
      clean = clean_reading(model, world.position(), z, next);
    }
    result.truth.push_back(world.position());
    info.truth_after = world.position();
    info.at_goal = world.at_goal();
    if (options.on_cycle) options.on_cycle(info);
    if (world.at_goal()) {
      result.reached_goal = true;
      break;
    }
  }
  firmware.stop();
  result.faults = faults.counts();
  return result;
}

nlohmann::json loop_result_json(const LoopResult& r, const nlohmann::json& profile) {
  std::uint32_t accepted = 0, rejected = 0;
  if (!r.telemetry.empty()) {
    accepted = r.telemetry.back().readings_accepted;
    rejected = r.telemetry.back().readings_rejected;
  }
  return {{"reached_goal", r.reached_goal},
          {"collisions", r.collisions},
          {"steps", r.steps},
          {"total_reward", r.total_reward},
          {"planning_time_s", r.planning_time_s},
          {"actions", r.actions},
          {"holds", r.holds},
          {"readings", {{"accepted", accepted}, {"rejected", rejected}}},
          {"faults", to_json(r.faults)},
          {"firmware", profile}};
}

}  // namespace sextant::beacon::host
