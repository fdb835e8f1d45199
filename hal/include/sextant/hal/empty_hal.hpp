#pragma once
// The empty board (ArduPilot's HAL_Empty) for tests: drivers that do nothing
// on their own but remember what they were asked, a clock the test moves, and
// a sensor the test feeds from a fixed-capacity queue. No heap.
#include <array>
#include <cstddef>
#include <cstdint>

#include "sextant/hal/hal.hpp"

namespace sextant::hal {

// Yields the readings pushed into it, oldest first.
template <typename Value>
class QueuedSensor final : public Sensor<Value> {
 public:
  static constexpr std::size_t kCapacity = 64;

  // false (and nothing queued) when the queue is full.
  [[nodiscard]] bool push(const Reading<Value>& reading) {
    if (count_ == kCapacity) return false;
    queue_[(head_ + count_) % kCapacity] = reading;
    ++count_;
    return true;
  }
  [[nodiscard]] bool poll(Reading<Value>& out) override {
    if (count_ == 0) return false;
    out = queue_[head_];
    head_ = (head_ + 1) % kCapacity;
    --count_;
    return true;
  }
  [[nodiscard]] std::size_t pending() const { return count_; }

 private:
  std::array<Reading<Value>, kCapacity> queue_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

// Remembers the last command and counts them.
class RecordingActuator final : public Actuator {
 public:
  explicit RecordingActuator(std::uint32_t num_actions = 4) : num_actions_(num_actions) {}

  [[nodiscard]] Status apply(std::uint32_t action) override {
    if (action >= num_actions_) return Status::invalid_argument;
    last_action_ = action;
    holding_ = false;
    ++applied_;
    return Status::ok;
  }
  void hold() override {
    holding_ = true;
    ++holds_;
  }

  [[nodiscard]] std::uint32_t last_action() const { return last_action_; }
  [[nodiscard]] bool holding() const { return holding_; }
  [[nodiscard]] std::uint32_t applied() const { return applied_; }
  [[nodiscard]] std::uint32_t holds() const { return holds_; }

 private:
  std::uint32_t num_actions_;
  std::uint32_t last_action_ = 0;
  bool holding_ = false;
  std::uint32_t applied_ = 0;
  std::uint32_t holds_ = 0;
};

// A clock that moves only when told; optionally by `auto_step_us` on every
// reading (so a deadline expires after a known number of checks).
class ManualClock final : public Clock {
 public:
  explicit ManualClock(std::uint64_t start_us = 0, std::uint64_t auto_step_us = 0)
      : now_us_(start_us), auto_step_us_(auto_step_us) {}

  [[nodiscard]] std::uint64_t now_us() const override {
    const std::uint64_t t = now_us_;
    now_us_ += auto_step_us_;
    return t;
  }
  void advance(std::uint64_t us) { now_us_ += us; }
  void set(std::uint64_t us) {
    if (us > now_us_) now_us_ = us;  // monotonic: never goes back
  }

 private:
  mutable std::uint64_t now_us_;
  std::uint64_t auto_step_us_;
};

// Keeps the last record and the last log line (truncated to its buffer).
class RecordingTelemetry final : public Telemetry {
 public:
  static constexpr std::size_t kLineCapacity = 96;

  void record(const StepRecord& r) override {
    last_record_ = r;
    ++records_;
  }
  void log(LogLevel level, const char* message) override {
    last_level_ = level;
    std::size_t i = 0;
    for (; message != nullptr && message[i] != '\0' && i + 1 < kLineCapacity; ++i) last_line_[i] = message[i];
    last_line_[i] = '\0';
    ++lines_;
  }

  [[nodiscard]] const StepRecord& last_record() const { return last_record_; }
  [[nodiscard]] std::uint32_t records() const { return records_; }
  [[nodiscard]] const char* last_line() const { return last_line_.data(); }
  [[nodiscard]] LogLevel last_level() const { return last_level_; }
  [[nodiscard]] std::uint32_t lines() const { return lines_; }

 private:
  StepRecord last_record_{};
  std::uint32_t records_ = 0;
  std::array<char, kLineCapacity> last_line_{};
  LogLevel last_level_ = LogLevel::info;
  std::uint32_t lines_ = 0;
};

// The four drivers together, wired as a Hal for readings of type `Value`.
template <typename Value>
struct EmptyHal {
  QueuedSensor<Value> sensor;
  RecordingActuator actuator;
  ManualClock clock;
  RecordingTelemetry telemetry;
  Hal<Value> hal() { return Hal<Value>{sensor, actuator, clock, telemetry}; }
};

}  // namespace sextant::hal
