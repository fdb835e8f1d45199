// The conversion behind the M7's instruction counts (sextant pil's
// instructions_per_plan): under qemu's -icount shift=0 every instruction is
// 1 ns of virtual time, and the board's 25 MHz TIMER0, read through
// hal::CounterClock, counts that time. A loop of a known number of
// instructions must read as that many nanoseconds, to the clock's 1 us
// resolution. Without -icount (virtual time follows the host's real time)
// the reading is whatever the host's speed gives, and the check fails.
// Exit 0 when the reading matches, 1 otherwise; the reading goes to the
// semihosting console.
#include <cstdint>

#include "cmsdk_timer.hpp"
#include "semihost.hpp"
#include "sextant/hal/counter_clock.hpp"

namespace {

using sextant::board::debug_write;
using sextant::board::debug_write_number;

// `iterations` times a two-instruction loop (subs, bne): 2 * iterations instructions.
void spin(std::uint32_t iterations) {
  __asm volatile(
      "1: subs %0, %0, #1\n"
      "   bne 1b\n"
      : "+r"(iterations)
      :
      : "cc");
}

}  // namespace

int main() {
  sextant::board::CmsdkTimer timer;
  timer.start();
  const sextant::hal::CounterClock clock(timer, sextant::board::CmsdkTimer::kTicksPerUs);
  constexpr std::uint32_t kIterations = 10'000'000;              // 2 * 10^7 instructions
  constexpr std::uint64_t kExpectedUs = 2 * kIterations / 1000;  // = 20,000 us at 1 ns per instruction
  const std::uint64_t t0 = clock.now_us();
  spin(kIterations);
  const std::uint64_t elapsed = clock.now_us() - t0;
  debug_write("icount calibration: 2e7 instructions read as ");
  debug_write_number(elapsed);
  debug_write(" us on the board timer (expected 20000 +- 1)\n");
  // +-1 us: each reading is truncated to the microsecond; the reads
  // themselves and the call add a few dozen instructions (< 0.1 us).
  return elapsed + 1 >= kExpectedUs && elapsed <= kExpectedUs + 1 ? 0 : 1;
}
