// The firmware image for the onboard computer (aarch64 Linux; also builds on
// the x86 host): the application chosen for the build (firmware/image.hpp) on the mission loop, with the link on
// stdin/stdout and the planner's deadline on the monotonic clock. `sextant pil --target aarch64` starts it under
// qemu-aarch64 with pipes. Exit codes: 0 after the host's shutdown, 1 if the host went away, 2 if the mission could not
// start, 70 on a panic.
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include "sextant/firmware/image.hpp"

namespace {

class StdioStream final : public sextant::hal::ByteStream {
 public:
  std::size_t read(std::span<std::uint8_t> out) override {
    for (;;) {
      const ssize_t n = ::read(STDIN_FILENO, out.data(), out.size());
      if (n >= 0) return static_cast<std::size_t>(n);
      if (errno != EINTR) return 0;
    }
  }
  void write(std::span<const std::uint8_t> bytes) override {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(STDOUT_FILENO, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) _exit(1);  // the host went away
      done += static_cast<std::size_t>(n);
    }
  }
};

// The computer's monotonic clock: the planning deadline's (the link's clock,
// the host's tick time, stands still during a cycle).
class MonotonicClock final : public sextant::hal::Clock {
 public:
  [[nodiscard]] std::uint64_t now_us() const override {
    timespec t{};
    (void)::clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<std::uint64_t>(t.tv_sec) * 1'000'000u + static_cast<std::uint64_t>(t.tv_nsec) / 1000u;
  }
};

void write_stderr(const char* s) { (void)!::write(STDERR_FILENO, s, std::strlen(s)); }

// The board's panic hook: report on stderr (stdout is the link) and stop.
void board_panic(const char* message, const char* file, int) {
  write_stderr("firmware panic: ");
  write_stderr(message);
  write_stderr(" at ");
  write_stderr(file);
  write_stderr("\n");
  _exit(70);
}

using Firmware = sextant::firmware::ImageFirmware;
using Runner = sextant::firmware::LinkRunner<Firmware>;

StdioStream g_stream;
MonotonicClock g_plan_clock;
Firmware::Image g_image;
Runner g_runner(g_image.adapter, g_stream, &g_plan_clock);

}  // namespace

int main() {
  sextant::set_panic_handler(board_panic);
  return g_runner.run();
}
