#pragma once
// Driver of the ARM CMSDK APB timer (the MPS2's TIMER0 at 0x40000000 and
// TIMER1 at 0x40001000, clocked by the board's 25 MHz SYSCLK) as a
// free-running 32-bit counter: hal::CounterClock turns it into the board's
// monotonic clock. The timer counts down from its reload value and reloads
// after zero; with the reload at 2^32 - 1 its period is exactly 2^32 ticks
// (171.8 s at 25 MHz), so the complement of its value counts up modulo 2^32,
// which is what CounterClock's wrap handling expects. No interrupt is used.
#include <cstdint>

#include "sextant/hal/counter_clock.hpp"

namespace sextant::board {

class CmsdkTimer final : public hal::Counter32 {
 public:
  static constexpr std::uintptr_t kTimer0 = 0x40000000u;
  // The MPS2 FPGA images clock the APB timers with SYSCLK (qemu: 25 MHz).
  static constexpr std::uint32_t kTicksPerUs = 25;

  explicit CmsdkTimer(std::uintptr_t base = kTimer0) : base_(base) {}

  // Loads the counter with 2^32 - 1 and starts it (no interrupt, internal clock).
  void start();

  // Ticks since start(), modulo 2^32.
  [[nodiscard]] std::uint32_t read() const override { return ~reg(kValue); }

 private:
  static constexpr std::uintptr_t kCtrl = 0x00, kValue = 0x04, kReload = 0x08, kIntClear = 0x0C;
  static constexpr std::uint32_t kCtrlEnable = 1u << 0;

  volatile std::uint32_t& reg(std::uintptr_t offset) const {
    return *reinterpret_cast<volatile std::uint32_t*>(base_ + offset);
  }

  std::uintptr_t base_;
};

}  // namespace sextant::board
