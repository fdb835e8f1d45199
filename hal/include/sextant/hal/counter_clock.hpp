#pragma once
// A monotonic 64-bit microsecond clock from a free-running 32-bit hardware
// counter (a CMSDK timer, DWT's cycle counter, a 24-bit SysTick scaled up):
// the counter wraps every 2^32 ticks (about 43 s at 100 MHz), the clock does
// not. Correct as long as now_us() is read at least once per wrap period,
// which a control loop does every cycle.
#include <cstdint>

#include "sextant/hal/clock.hpp"

namespace sextant::hal {

// Reads the raw counter; a board implements it over its timer register.
class Counter32 {
 public:
  virtual ~Counter32() = default;
  // The counter's current value, counting up (a down-counter returns ~value).
  [[nodiscard]] virtual std::uint32_t read() const = 0;
};

class CounterClock final : public Clock {
 public:
  // `ticks_per_us`: the counter's rate (>= 1; e.g. 25 for a 25 MHz timer).
  CounterClock(const Counter32& counter, std::uint32_t ticks_per_us)
      : counter_(counter), ticks_per_us_(ticks_per_us == 0 ? 1 : ticks_per_us), last_raw_(counter.read()) {}

  [[nodiscard]] std::uint64_t now_us() const override {
    const std::uint32_t raw = counter_.read();
    // Modular subtraction: correct across one wrap of the counter.
    ticks_ += static_cast<std::uint32_t>(raw - last_raw_);
    last_raw_ = raw;
    return ticks_ / ticks_per_us_;
  }

 private:
  const Counter32& counter_;
  std::uint32_t ticks_per_us_;
  mutable std::uint32_t last_raw_;
  mutable std::uint64_t ticks_ = 0;  // since construction
};

}  // namespace sextant::hal
