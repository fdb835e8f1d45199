#pragma once
// The mission loop (sense -> gate -> filter -> plan -> act -> report), written
// only against hal/ and core/, the same for every application and every
// board: the host simulator, the aarch64 executable and the Cortex-M7 image.
// An application supplies its adapter (firmware/mission_adapter.hpp).
//
// Two clocks: the board's clock (hal::Hal::clock) stamps the mission (the
// sensor timeout, the readings' age, the telemetry's time), and the planning
// clock bounds and times each planning session. They are the same clock
// unless the board hands the loop another one: behind the link the board's
// clock is the host's tick time, which stands still during a cycle, so an
// image that wants its planning deadline to expire passes its own hardware
// timer (firmware/link_runner.hpp) and the mission's own times stay the host's.
//
// Fixed memory, no heap: the belief is inline, the planner (with its pool) is
// the caller's object.
//
// One cycle:
//  1. move the particles by the action commanded in the previous cycle;
//  2. take every reading that has arrived and pass it through the adapter's
//     gate against the predicted belief; reweight by the last reading that
//     passes (at most one per cycle, the newest, so a burst of readings
//     cannot overweight the filter);
//  3. if no valid reading has passed for sensor_timeout_us: hold still and say
//     so (once), until readings pass again ("resuming");
//  4. when the adapter's goal test holds: hold, done;
//  5. otherwise plan with a deadline of plan_budget_us on the planning clock
//     and command the actuator;
//  6. send one telemetry record.
#include <array>
#include <cstdint>

#include "sextant/firmware/mission_adapter.hpp"
#include "sextant/firmware/mission_config.hpp"
#include "sextant/hal/hal.hpp"
#include "sextant/sparse/particle_belief.hpp"
#include "sextant/sparse/particle_filter.hpp"
#include "sextant/sparse/workers.hpp"

namespace sextant::firmware {

template <int NumVerdicts>
struct GateCounts {
  std::array<std::uint32_t, NumVerdicts> by_verdict{};
  [[nodiscard]] std::uint32_t accepted() const { return by_verdict[0]; }
  [[nodiscard]] std::uint32_t rejected() const {
    std::uint32_t n = 0;
    for (std::size_t i = 1; i < by_verdict.size(); ++i) n += by_verdict[i];
    return n;
  }
};

struct CycleReport {
  hal::LoopMode mode = hal::LoopMode::acting;
  bool acted = false;
  std::uint32_t action = 0;
  bool planned = false;
  Status plan_status = Status::ok;
  std::uint64_t plan_time_us = 0;
  std::uint32_t readings_seen = 0;
  bool reading_used = false;
};

template <MissionAdapter Adapter, typename Planner, std::size_t N>
class MissionLoop {
 public:
  using Model = typename Adapter::Model;
  using Reading = typename Adapter::Reading;
  using Belief = sparse::ParticleBelief<typename Model::State, N>;
  using Counts = GateCounts<Adapter::kNumVerdicts>;
  // The planner's parallel workspace (sparse/workers.hpp).
  using Workers = typename sparse::WorkersOf<Planner>::type;

  // `adapter`, `planner` and the drivers behind `hal` (and `plan_clock`) must
  // outlive the loop. Without `plan_clock` the planner runs on hal.clock.
  MissionLoop(Adapter& adapter, const MissionConfig& config, Planner& planner, hal::Hal<Reading> hal)
      : MissionLoop(adapter, config, planner, hal, hal.clock) {}
  MissionLoop(Adapter& adapter, const MissionConfig& config, Planner& planner, hal::Hal<Reading> hal,
              const hal::Clock& plan_clock)
      : adapter_(&adapter), config_(config), planner_(&planner), hal_(hal), plan_clock_(&plan_clock) {}

  // Checks the settings and samples the initial belief. invalid_argument if
  // the application or the settings are out of range (nothing runs then).
  Status start(std::uint64_t seed) {
    if (adapter_->validate() != Status::ok || validate(config_) != Status::ok ||
        static_cast<std::size_t>(config_.filter_particles) > N) {
      return Status::invalid_argument;
    }
    seed_ = seed;
    const Status s = adapter_->sample_initial_belief(static_cast<std::size_t>(config_.filter_particles), seed, belief_);
    if (s != Status::ok) return s;
    adapter_->reset();
    counts_ = Counts{};
    mode_ = hal::LoopMode::acting;
    last_action_ = -1;
    step_ = 0;
    last_valid_us_ = hal_.clock.now_us();
    started_ = true;
    return Status::ok;
  }

  CycleReport cycle() {
    SEXTANT_CHECK(started_);
    CycleReport report;
    const std::uint64_t now = hal_.clock.now_us();

    // 1. The robot moved by last cycle's action (not while it held still).
    if (last_action_ >= 0) {
      sparse::filter_predict(adapter_->model(), belief_, last_action_, stream(0));
    }

    // 2. Readings.
    hal::Reading<Reading> reading;
    hal::Reading<Reading> chosen;
    bool have = false;
    const bool holding = mode_ == hal::LoopMode::holding;
    while (hal_.sensor.poll(reading)) {
      ++report.readings_seen;
      const std::uint8_t v = adapter_->gate(reading, belief_, now, holding);
      ++counts_.by_verdict[v < Adapter::kNumVerdicts ? v : Adapter::kNumVerdicts - 1];
      if (v == 0) {
        chosen = reading;
        have = true;
      }
    }
    if (have) {
      update(adapter_->observation(chosen.value));
      last_valid_us_ = now;
      report.reading_used = true;
    }

    // 3. Sensor loss.
    if (mode_ == hal::LoopMode::holding && have) {
      hal_.telemetry.log(hal::LogLevel::info, "readings back: resuming");
      mode_ = hal::LoopMode::acting;
    } else if (mode_ != hal::LoopMode::holding && elapsed_us(now, last_valid_us_) > config_.sensor_timeout_us) {
      hal_.telemetry.log(hal::LogLevel::warning, "sensor lost: no valid reading within the timeout, holding still");
      mode_ = hal::LoopMode::holding;
    }

    // 4./5. Act.
    if (mode_ != hal::LoopMode::holding) mode_ = adapter_->done(belief_) ? hal::LoopMode::done : hal::LoopMode::acting;
    if (mode_ == hal::LoopMode::acting) {
      plan(report);
    } else {
      hal_.actuator.hold();
      last_action_ = -1;
    }
    report.mode = mode_;

    // 6. Report.
    hal::StepRecord record;
    record.step = step_;
    record.time_us = now;
    record.mode = mode_;
    record.action = report.action;
    record.acted = report.acted;
    record.summary = adapter_->summary(belief_);
    record.readings_accepted = counts_.accepted();
    record.readings_rejected = counts_.rejected();
    record.plan_status = report.plan_status;
    record.plan_time_us = report.plan_time_us;
    hal_.telemetry.record(record);
    ++step_;
    return report;
  }

  // Plans on the workers' executor from the next cycle on (a Linux board's
  // thread pool; null: serially, as the MCU boards do). The actions are the
  // same either way: only the planning time changes.
  void use_workers(Workers* workers) { workers_ = workers; }

  // The planning deadline of each cycle from now on (the config's
  // plan_budget_us); invalid_argument for 0, which would leave no time to plan.
  Status set_plan_budget_us(std::uint64_t budget_us) {
    if (budget_us == 0) return Status::invalid_argument;
    config_.plan_budget_us = budget_us;
    return Status::ok;
  }

  [[nodiscard]] const Belief& belief() const { return belief_; }
  [[nodiscard]] const Counts& gate_counts() const { return counts_; }
  [[nodiscard]] hal::LoopMode mode() const { return mode_; }
  [[nodiscard]] std::uint32_t steps() const { return step_; }
  [[nodiscard]] const Adapter& adapter() const { return *adapter_; }
  // The last planning session's result (valid after a cycle that planned).
  [[nodiscard]] const typename Planner::Result& last_plan() const { return last_plan_; }
  [[nodiscard]] const Planner& planner() const { return *planner_; }

 private:
  static constexpr std::uint64_t kFilterKey = 0xF17E5A7Bull;

  // Time from `since` to `now`. A board clock that reads earlier than a time
  // it gave before breaks hal::Clock's contract; the unsigned difference
  // would then wrap to ~2^64 and declare the sensor lost, so such a step back
  // counts as no time at all.
  static constexpr std::uint64_t elapsed_us(std::uint64_t now, std::uint64_t since) {
    return now >= since ? now - since : 0;
  }

  // The filter's draws of this cycle: 0 the motion, 1 the resampling.
  [[nodiscard]] RandomStream stream(std::uint32_t purpose) const {
    return RandomStream(seed_, child_key(kFilterKey, step_, purpose), Purpose::filter);
  }

  void plan(CycleReport& report) {
    sparse::SparseParams p = config_.planner;
    p.seed = mix64(seed_ ^ mix64(static_cast<std::uint64_t>(step_) + 0x5E55ull));
    const std::uint64_t t0 = plan_clock_->now_us();
    const hal::ClockDeadline deadline(*plan_clock_, config_.plan_budget_us);
    const typename Planner::Result& result = last_plan_ =
        sparse::plan_with_workers(*planner_, adapter_->model(), belief_, p, deadline, workers_);
    report.plan_time_us = elapsed_us(plan_clock_->now_us(), t0);
    report.planned = true;
    report.plan_status = result.status;
    // A failed session still names its best action so far; only an invalid
    // request (nothing evaluated) leaves the robot holding.
    if (result.status == Status::invalid_argument) {
      hal_.actuator.hold();
      last_action_ = -1;
      return;
    }
    report.action = static_cast<std::uint32_t>(result.action);
    report.acted = hal_.actuator.apply(report.action) == Status::ok;
    if (!report.acted) hal_.actuator.hold();
    last_action_ = report.acted ? result.action : -1;
  }

  void update(const typename Model::Observation& z) {
    // The action that led here; a reading while holding still follows no
    // action, and is weighed as after action 0.
    const int a = last_action_ >= 0 ? last_action_ : 0;
    if (sparse::filter_reweight(adapter_->model(), belief_, z, a) != Status::ok) {
      hal_.telemetry.log(hal::LogLevel::warning, "filter: no particle explains the reading, weights reset");
    }
    (void)sparse::filter_resample(belief_, stream(1));
  }

  Adapter* adapter_;
  MissionConfig config_;
  Planner* planner_;
  Workers* workers_ = nullptr;
  hal::Hal<Reading> hal_;
  const hal::Clock* plan_clock_;
  Belief belief_{};
  typename Planner::Result last_plan_{};
  Counts counts_{};
  hal::LoopMode mode_ = hal::LoopMode::acting;
  int last_action_ = -1;
  std::uint32_t step_ = 0;
  std::uint64_t seed_ = 0;
  std::uint64_t last_valid_us_ = 0;
  bool started_ = false;
};

}  // namespace sextant::firmware
