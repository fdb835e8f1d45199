#pragma once
// The mission application (sense -> gate -> filter -> plan -> act -> report),
// written only against hal/ and core/. Every board runs this same code: the
// host simulator (sim_host/world/sim_board), the aarch64 executable and the
// Cortex-M7 image (firmware/boards/*). Fixed memory, no heap: the belief is
// inline, the planner (with its pool) is the caller's object.
//
// One cycle:
//  1. move the particles by the action commanded in the previous cycle;
//  2. take every reading that has arrived, screen it (flag, NaN/inf, range,
//     beacon, timing, stuck) and check its innovation against the predicted
//     belief; reweight by the last reading that passes (at most one per cycle,
//     the newest, so a burst of readings cannot overweight the filter);
//  3. if no valid reading has passed for sensor_timeout_us: hold still and say
//     so (once), until readings pass again ("resuming");
//  4. at the goal (the estimate within half the goal radius, tightly): hold;
//  5. otherwise plan with a deadline of plan_budget_us on the board's clock
//     and command the drive;
//  6. send one telemetry record.
#include <array>
#include <cmath>
#include <cstdint>

#include "sextant/beacon/beacon_mission.hpp"
#include "sextant/beacon/beacon_model.hpp"
#include "sextant/firmware/mission_config.hpp"
#include "sextant/firmware/reading_gate.hpp"
#include "sextant/hal/hal.hpp"
#include "sextant/sparse/particle_belief.hpp"

namespace sextant::firmware {

struct GateCounts {
  std::array<std::uint32_t, kNumVerdicts> by_verdict{};
  [[nodiscard]] std::uint32_t accepted() const { return by_verdict[0]; }
  [[nodiscard]] std::uint32_t rejected() const {
    std::uint32_t n = 0;
    for (int i = 1; i < kNumVerdicts; ++i) n += by_verdict[static_cast<std::size_t>(i)];
    return n;
  }
};

struct CycleReport {
  hal::MissionMode mode = hal::MissionMode::tracking;
  bool acted = false;
  std::uint32_t action = 0;
  bool planned = false;
  Status plan_status = Status::ok;
  std::uint64_t plan_time_us = 0;
  std::uint32_t readings_seen = 0;
  bool reading_used = false;
};

template <typename Planner, std::size_t N>
class MissionApp {
 public:
  using Belief = sparse::ParticleBelief<beacon::Point2, N>;

  // `mission`, `planner` and the drivers behind `hal` must outlive the app.
  MissionApp(const beacon::BeaconMission& mission, const MissionConfig& config, Planner& planner, hal::Hal hal)
      : mission_(&mission), model_(mission.model), config_(config), planner_(&planner), hal_(hal),
        gate_(config.gate) {}

  // Checks the settings and samples the initial belief. invalid_argument if
  // the mission or the settings are out of range (nothing runs then).
  Status start(std::uint64_t seed) {
    if (beacon::validate(*mission_) != Status::ok || validate(config_) != Status::ok ||
        static_cast<std::size_t>(config_.filter_particles) > N) {
      return Status::invalid_argument;
    }
    seed_ = seed;
    const Status s = beacon::sample_initial_belief(*mission_, static_cast<std::size_t>(config_.filter_particles),
                                                   seed, belief_);
    if (s != Status::ok) return s;
    gate_ = ReadingGate(config_.gate);
    counts_ = GateCounts{};
    mode_ = hal::MissionMode::tracking;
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
    if (last_action_ >= 0) predict(last_action_);

    // 2. Readings.
    hal::BeaconReading reading;
    hal::BeaconReading chosen;
    bool have = false;
    const bool holding = mode_ == hal::MissionMode::holding;
    while (hal_.sensor.poll(reading)) {
      ++report.readings_seen;
      GateVerdict v = gate_.screen(reading, static_cast<std::uint32_t>(model_.params().beacons.size()), now);
      if (v == GateVerdict::accepted) v = gate_.innovation(reading, predict_reading(reading.beacon), holding);
      ++counts_.by_verdict[static_cast<std::size_t>(v)];
      if (v == GateVerdict::accepted) {
        gate_.accepted(reading);
        chosen = reading;
        have = true;
      }
    }
    if (have) {
      update({chosen.measurement[0], chosen.measurement[1]});
      last_valid_us_ = now;
      report.reading_used = true;
    }

    // 3. Sensor loss.
    if (mode_ == hal::MissionMode::holding && have) {
      hal_.telemetry.log(hal::LogLevel::info, "readings back: resuming");
      mode_ = hal::MissionMode::tracking;
    } else if (mode_ != hal::MissionMode::holding && elapsed_us(now, last_valid_us_) > config_.sensor_timeout_us) {
      hal_.telemetry.log(hal::LogLevel::warning, "sensor lost: no valid reading within the timeout, holding still");
      mode_ = hal::MissionMode::holding;
    }

    // 4./5. Act.
    if (mode_ != hal::MissionMode::holding) mode_ = at_goal() ? hal::MissionMode::goal : hal::MissionMode::tracking;
    if (mode_ == hal::MissionMode::tracking) {
      plan(report);
    } else {
      hal_.drive.hold();
      last_action_ = -1;
    }
    report.mode = mode_;

    // 6. Report.
    hal::TelemetryRecord record;
    record.step = step_;
    record.time_us = now;
    record.mode = mode_;
    record.action = report.action;
    record.acted = report.acted;
    const std::array<double, 2> m = mean();
    record.estimate = m;
    record.spread = spread(m);
    record.readings_accepted = counts_.accepted();
    record.readings_rejected = counts_.rejected();
    record.plan_status = report.plan_status;
    record.plan_time_us = report.plan_time_us;
    hal_.telemetry.record(record);
    ++step_;
    return report;
  }

  [[nodiscard]] const Belief& belief() const { return belief_; }
  [[nodiscard]] const GateCounts& gate_counts() const { return counts_; }
  [[nodiscard]] hal::MissionMode mode() const { return mode_; }
  [[nodiscard]] std::uint32_t steps() const { return step_; }
  [[nodiscard]] std::array<double, 2> estimate() const { return mean(); }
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

  void plan(CycleReport& report) {
    sparse::SparseParams p = config_.planner;
    p.seed = mix64(seed_ ^ mix64(static_cast<std::uint64_t>(step_) + 0x5E55ull));
    const std::uint64_t t0 = hal_.clock.now_us();
    const hal::ClockDeadline deadline(hal_.clock, config_.plan_budget_us);
    const typename Planner::Result& result = last_plan_ = planner_->plan(model_, belief_, p, deadline);
    report.plan_time_us = hal_.clock.now_us() - t0;
    report.planned = true;
    report.plan_status = result.status;
    // A failed session still names its best action so far; only an invalid
    // request (nothing evaluated) leaves the robot holding.
    if (result.status == Status::invalid_argument) {
      hal_.drive.hold();
      last_action_ = -1;
      return;
    }
    report.action = static_cast<std::uint32_t>(result.action);
    report.acted = hal_.drive.apply(report.action) == Status::ok;
    if (!report.acted) hal_.drive.hold();
    last_action_ = report.acted ? result.action : -1;
  }

  void predict(int action) {
    const RandomStream motion(seed_, child_key(kFilterKey, step_, 0), Purpose::filter);
    for (std::size_t i = 0; i < belief_.size(); ++i) {
      belief_.state(i) = model_.step(belief_.state(i), action, motion, static_cast<std::uint32_t>(i));
    }
  }

  void update(const beacon::Point2& z) {
    const int a = last_action_ >= 0 ? last_action_ : 0;  // the beacon model's likelihood ignores a
    for (std::size_t i = 0; i < belief_.size(); ++i) {
      belief_.set_log_weight(i, belief_.log_weight(i) + model_.log_observation(z, belief_.state(i), a));
    }
    if (belief_.normalise() != Status::ok) {
      hal_.telemetry.log(hal::LogLevel::warning, "filter: no particle explains the reading, weights reset");
    }
    const RandomStream resampling(seed_, child_key(kFilterKey, step_, 1), Purpose::filter);
    (void)belief_.resample_if_degenerate(resampling, 0);
  }

  [[nodiscard]] std::array<double, 2> mean() const {
    std::array<double, 2> m{};
    for (std::size_t i = 0; i < belief_.size(); ++i) {
      m[0] += belief_.weight(i) * belief_.state(i).x;
      m[1] += belief_.weight(i) * belief_.state(i).y;
    }
    return m;
  }

  [[nodiscard]] double spread(const std::array<double, 2>& m) const {
    double s = 0.0;
    for (std::size_t i = 0; i < belief_.size(); ++i) {
      const double dx = belief_.state(i).x - m[0], dy = belief_.state(i).y - m[1];
      s += belief_.weight(i) * (dx * dx + dy * dy);
    }
    return std::sqrt(s);
  }

  // Mean and covariance of x - x_b over the particles, plus the sensor's
  // noise at the mean's distance from the beacon.
  [[nodiscard]] PredictedReading predict_reading(std::uint32_t beacon_index) const {
    const beacon::Point2& b = model_.params().beacons[beacon_index];
    const std::array<double, 2> m = mean();
    PredictedReading p;
    p.mean = {m[0] - b.x, m[1] - b.y};
    for (std::size_t i = 0; i < belief_.size(); ++i) {
      const double w = belief_.weight(i);
      const double dx = belief_.state(i).x - m[0], dy = belief_.state(i).y - m[1];
      p.cov[0][0] += w * dx * dx;
      p.cov[0][1] += w * dx * dy;
      p.cov[1][1] += w * dy * dy;
    }
    const double var = model_.observation_variance(std::sqrt(p.mean[0] * p.mean[0] + p.mean[1] * p.mean[1]));
    p.cov[0][0] += var;
    p.cov[1][1] += var;
    p.cov[1][0] = p.cov[0][1];
    return p;
  }

  [[nodiscard]] bool at_goal() const {
    const std::array<double, 2> m = mean();
    const double dx = m[0] - model_.params().goal.x, dy = m[1] - model_.params().goal.y;
    const double half = 0.5 * mission_->goal_radius;
    return dx * dx + dy * dy <= half * half && spread(m) <= half;
  }

  const beacon::BeaconMission* mission_;
  beacon::BeaconModel model_;
  MissionConfig config_;
  Planner* planner_;
  hal::Hal hal_;
  Belief belief_{};
  typename Planner::Result last_plan_{};
  ReadingGate gate_;
  GateCounts counts_{};
  hal::MissionMode mode_ = hal::MissionMode::tracking;
  int last_action_ = -1;
  std::uint32_t step_ = 0;
  std::uint64_t seed_ = 0;
  std::uint64_t last_valid_us_ = 0;
  bool started_ = false;
};

}  // namespace sextant::firmware
