// The firmware image for the onboard computer (aarch64 Linux; also builds on
// the x86 host): the application chosen for the build (firmware/image.hpp) on the mission loop, with the link on
// stdin/stdout and the planner's deadline on the monotonic clock. `sextant pil --target aarch64` starts it under
// qemu-aarch64 with pipes. It plans on a pool of worker threads, one per online core (at most kImageWorkers;
// SEXTANT_THREADS=N sets the count), made before the first mission; the actions are the same for every count. Exit
// codes: 0 after the host's shutdown, 1 if the host went away, 2 if the mission could not start or SEXTANT_THREADS is
// not a count in [1, kImageWorkers], 70 on a panic.
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "sextant/firmware/image.hpp"
#include "sextant/sparse/workers.hpp"
#include "sextant/threads/thread_pool.hpp"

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

// The most worker threads the image plans on (their engines are static).
constexpr std::size_t kImageWorkers = 8;

StdioStream g_stream;
MonotonicClock g_plan_clock;
Firmware::Image g_image;
Runner g_runner(g_image.adapter, g_stream, &g_plan_clock);
sextant::threads::ThreadPool g_pool;
sextant::sparse::InlineWorkers<Firmware::Planner, kImageWorkers> g_workers;

// SEXTANT_THREADS, or every online core (capped); 0 for a value that is not a count in range.
std::size_t worker_count() {
  if (const char* text = std::getenv("SEXTANT_THREADS"); text != nullptr) {
    char* end = nullptr;
    const unsigned long n = std::strtoul(text, &end, 10);
    const bool whole = end != text && *end == '\0' && text[0] != '-';
    return whole && n >= 1 && n <= kImageWorkers ? static_cast<std::size_t>(n) : 0;
  }
  const long online = ::sysconf(_SC_NPROCESSORS_ONLN);
  if (online < 1) return 1;
  return static_cast<std::size_t>(online) < kImageWorkers ? static_cast<std::size_t>(online) : kImageWorkers;
}

}  // namespace

int main() {
  sextant::set_panic_handler(board_panic);
  const std::size_t workers = worker_count();
  if (workers == 0) {
    write_stderr("firmware: SEXTANT_THREADS: expected a thread count in [1, 8]\n");
    return 2;
  }
  // More than one worker: plan on the pool (one thread is the serial planner).
  if (workers > 1) {
    if (g_pool.start(workers) == sextant::Status::ok && g_workers.attach(g_pool)) {
      g_runner.use_workers(&g_workers.workers);
    } else {
      write_stderr("firmware: the worker threads did not start; planning on one thread\n");
    }
  }
  return g_runner.run(sextant::firmware::kImageApplication);
}
