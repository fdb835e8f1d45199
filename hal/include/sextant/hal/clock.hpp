#pragma once
// The board's monotonic clock, and the planner's deadline built on it
// (core/ knows no clock: it asks a sextant::Deadline).
#include <cstdint>

#include "sextant/base/deadline.hpp"

namespace sextant::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  // Microseconds since an arbitrary start; never decreases.
  [[nodiscard]] virtual std::uint64_t now_us() const = 0;
};

// Expires once `clock` reaches `start + budget_us`.
class ClockDeadline final : public Deadline {
 public:
  ClockDeadline(const Clock& clock, std::uint64_t budget_us)
      : clock_(clock), end_us_(saturating_add(clock.now_us(), budget_us)) {}

  [[nodiscard]] bool expired() const override { return clock_.now_us() >= end_us_; }
  [[nodiscard]] std::uint64_t end_us() const { return end_us_; }

 private:
  static constexpr std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
    return a > UINT64_MAX - b ? UINT64_MAX : a + b;
  }

  const Clock& clock_;
  std::uint64_t end_us_;
};

}  // namespace sextant::hal
