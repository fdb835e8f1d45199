// The firmware image for the Cortex-M7 (qemu mps2-an500): the mission
// application with the link on UART0 (qemu's first -serial) and the
// planner's deadline on TIMER0 (25 MHz: under qemu's -icount shift=0 one tick
// is 40 instructions). Nothing here allocates or throws; tests/targets checks
// the linked image with nm.
// Exit codes (through semihosting): 0 after the host's shutdown, 2 if the
// mission could not start, 70 on a panic.
#include <cstdint>
#include <cstdlib>

#include "cmsdk_timer.hpp"
#include "cmsdk_uart.hpp"
#include "semihost.hpp"
#include "sextant/firmware/image.hpp"

namespace {

class UartStream final : public sextant::hal::ByteStream {
 public:
  explicit UartStream(sextant::board::CmsdkUart& uart) : uart_(&uart) {}
  // Busy-waits for the first byte, then takes what has already arrived.
  std::size_t read(std::span<std::uint8_t> out) override {
    std::size_t n = 0;
    while (n == 0) {
      while (n < out.size() && uart_->try_read_byte(out[n])) ++n;
    }
    return n;
  }
  void write(std::span<const std::uint8_t> bytes) override { uart_->write(bytes.data(), bytes.size()); }

 private:
  sextant::board::CmsdkUart* uart_;
};

// The panic's text goes to the semihosting debug console.
using sextant::board::debug_write;

void board_panic(const char* message, const char* file, int) {
  debug_write("firmware panic: ");
  debug_write(message);
  debug_write(" at ");
  debug_write(file);
  debug_write("\n");
  std::_Exit(70);
}

using Firmware = sextant::firmware::ImageFirmware;
using Runner = sextant::firmware::LinkRunner<Firmware>;

sextant::board::CmsdkUart g_uart;
UartStream g_stream(g_uart);
sextant::board::CmsdkTimer g_timer;
// Read at least once per wrap of the timer (171.8 s) while planning: every
// deadline check reads it, and a planning session is far shorter.
sextant::hal::CounterClock g_plan_clock(g_timer, sextant::board::CmsdkTimer::kTicksPerUs);
Firmware::Image g_image;
Runner g_runner(g_image.adapter, g_stream, &g_plan_clock);

}  // namespace

int main() {
  sextant::set_panic_handler(board_panic);
  g_uart.enable();
  g_timer.start();
  return g_runner.run(sextant::firmware::kImageApplication);
}
