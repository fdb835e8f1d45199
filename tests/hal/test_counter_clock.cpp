// hal::CounterClock: a 32-bit hardware counter extended to a monotonic
// 64-bit microsecond clock, across the counter's wrap.
#include <doctest/doctest.h>

#include <cstdint>

#include "sextant/hal/counter_clock.hpp"

using namespace sextant;

namespace {

class FakeCounter final : public hal::Counter32 {
 public:
  explicit FakeCounter(std::uint32_t start) : value_(start) {}
  [[nodiscard]] std::uint32_t read() const override { return value_; }
  void advance(std::uint32_t ticks) { value_ += ticks; }  // wraps modulo 2^32, as the hardware does

 private:
  std::uint32_t value_;
};

}  // namespace

TEST_CASE("the clock starts at zero wherever the counter stands") {
  FakeCounter counter(0xDEADBEEFu);
  const hal::CounterClock clock(counter, 25);
  CHECK(clock.now_us() == 0);
  counter.advance(25 * 1000);
  CHECK(clock.now_us() == 1000);
}

TEST_CASE("the clock keeps counting through the counter's wrap") {
  constexpr std::uint32_t kTicksPerUs = 25;  // a 25 MHz timer wraps every 171.8 s
  FakeCounter counter(0xFFFFFFFFu - 10 * kTicksPerUs);
  const hal::CounterClock clock(counter, kTicksPerUs);
  std::uint64_t previous = clock.now_us();
  std::uint64_t total_ticks = 0;
  // Ten minutes in 100 ms steps: the counter wraps three times.
  for (int k = 0; k < 6000; ++k) {
    counter.advance(100'000 * kTicksPerUs);
    total_ticks += 100'000ull * kTicksPerUs;
    const std::uint64_t now = clock.now_us();
    REQUIRE(now > previous);
    REQUIRE(now == total_ticks / kTicksPerUs);
    previous = now;
  }
  CHECK(previous == 600'000'000ull);
}

TEST_CASE("a down-counter read as its complement counts up") {
  // SysTick and the CMSDK timers count down; the board returns ~value.
  std::uint32_t down = 1000;
  class Down final : public hal::Counter32 {
   public:
    explicit Down(const std::uint32_t& v) : v_(v) {}
    [[nodiscard]] std::uint32_t read() const override { return ~v_; }

   private:
    const std::uint32_t& v_;
  } counter(down);
  const hal::CounterClock clock(counter, 1);
  down -= 2000;  // through zero
  CHECK(clock.now_us() == 2000);
}

TEST_CASE("a zero rate is taken as one tick per microsecond, not a division by zero") {
  FakeCounter counter(0);
  const hal::CounterClock clock(counter, 0);
  counter.advance(7);
  CHECK(clock.now_us() == 7);
}
