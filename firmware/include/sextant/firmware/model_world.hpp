#pragma once
// A simulated board whose world is the model itself: the true state moves by
// the model's transition under the commanded action, the sensor reads the
// model's observation of the state reached, and the reward is the model's.
// It lets any application fly its mission loop before it has a simulator of
// its own (`sextant run --problem NAME`, the consumer example) on the host or
// on a board, with no heap. The world's draws come from (seed, Purpose::world),
// apart from the filter's and the planner's, so the run is reproducible.
#include <cstdint>

#include "sextant/base/random.hpp"
#include "sextant/base/status.hpp"
#include "sextant/hal/hal.hpp"
#include "sextant/model/generative_model.hpp"

namespace sextant::firmware {

template <model::GenerativeModel M>
class ModelWorldBoard final : public hal::Sensor<typename M::Observation>,
                              public hal::Actuator,
                              public hal::Clock,
                              public hal::Telemetry {
 public:
  using State = typename M::State;
  using Observation = typename M::Observation;

  // What one period of the world did.
  struct WorldStep {
    bool acted = false;  // false: the robot held still (the truth stayed)
    int action = -1;
    double reward = 0.0;  // R(x, a) of the state acted in (0 while holding)
    State truth{};        // after the step
  };

  // `model` must outlive the board. `period_us`: simulated time per cycle.
  ModelWorldBoard(const M& model, const State& truth, std::uint64_t seed, std::uint64_t period_us = 1'000'000)
      : model_(&model), truth_(truth), seed_(seed), period_us_(period_us) {}

  // The world between two cycles: the last command moves the truth, one
  // period passes and the sensor reads the state reached. Call after each
  // cycle of the mission loop.
  WorldStep advance() {
    WorldStep s;
    const RandomStream motion(seed_, child_key(kWorldKey, step_, 0), Purpose::world);
    const RandomStream sensor(seed_, child_key(kWorldKey, step_, 1), Purpose::world);
    if (acted_) {
      s.acted = true;
      s.action = static_cast<int>(action_);
      s.reward = model_->reward(truth_, s.action);
      truth_ = model_->step(truth_, s.action, motion, 0);
    }
    now_us_ += period_us_;
    // A reading while holding follows no action; it is sampled as after action 0.
    const int a = acted_ ? static_cast<int>(action_) : 0;
    pending_.value = model_->sample_observation(truth_, a, sensor, 0);
    pending_.timestamp_us = now_us_;
    pending_.valid = true;
    has_pending_ = true;
    acted_ = false;
    ++step_;
    s.truth = truth_;
    return s;
  }

  [[nodiscard]] const State& truth() const { return truth_; }
  [[nodiscard]] const hal::StepRecord& last_record() const { return last_record_; }
  [[nodiscard]] std::uint32_t holds() const { return holds_; }

  // hal::Sensor: the reading of the last advance(), once.
  bool poll(hal::Reading<Observation>& out) override {
    if (!has_pending_) return false;
    out = pending_;
    has_pending_ = false;
    return true;
  }
  // hal::Actuator
  Status apply(std::uint32_t action) override {
    if (action >= static_cast<std::uint32_t>(model_->num_actions())) return Status::invalid_argument;
    action_ = action;
    acted_ = true;
    return Status::ok;
  }
  void hold() override {
    acted_ = false;
    ++holds_;
  }
  // hal::Clock: simulated time; stands still within a cycle, so planning
  // ends by its iteration budget and the run is deterministic.
  std::uint64_t now_us() const override { return now_us_; }
  // hal::Telemetry: the last record is kept; log lines are the caller's to
  // print (log_sink), or dropped.
  void record(const hal::StepRecord& record) override { last_record_ = record; }
  void log(hal::LogLevel level, const char* message) override {
    if (log_sink_ != nullptr) log_sink_(level, message);
  }
  void set_log_sink(void (*sink)(hal::LogLevel, const char*)) { log_sink_ = sink; }

  hal::Hal<Observation> hal() { return hal::Hal<Observation>{*this, *this, *this, *this}; }

 private:
  static constexpr std::uint64_t kWorldKey = 0x3017D5ull;

  const M* model_;
  State truth_;
  std::uint64_t seed_;
  std::uint64_t period_us_;
  std::uint64_t now_us_ = 0;
  std::uint32_t step_ = 0;
  std::uint32_t action_ = 0;
  bool acted_ = false;
  std::uint32_t holds_ = 0;
  hal::Reading<Observation> pending_{};
  bool has_pending_ = false;
  hal::StepRecord last_record_{};
  void (*log_sink_)(hal::LogLevel, const char*) = nullptr;
};

}  // namespace sextant::firmware
