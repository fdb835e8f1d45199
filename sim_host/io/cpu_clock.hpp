#pragma once
// The clocks every benchmark reports: the CPU time of the calling thread,
// because other load on a shared machine does not inflate it, and wall time
// since a start, for deadlines and for work on several threads.
#include <chrono>

namespace sextant::io {

// CPU time of the calling thread, in seconds (CLOCK_THREAD_CPUTIME_ID).
double thread_cpu_seconds();

// The least thread CPU time, in seconds, of `repeats` runs of `body`: the run
// least disturbed by interrupts and the other core's load.
template <typename Body>
double best_cpu_seconds(int repeats, Body&& body) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = thread_cpu_seconds();
    body();
    const double t = thread_cpu_seconds() - t0;
    best = t < best ? t : best;
  }
  return best;
}

// Seconds of wall clock (steady_clock) since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace sextant::io
