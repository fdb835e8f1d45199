#pragma once
// The clocks every benchmark reports: the CPU time of the calling thread,
// because other load on a shared machine does not inflate it, and wall time
// since a start, for deadlines and for work on several threads.
#include <chrono>

namespace sextant::io {

// CPU time of the calling thread, in seconds (CLOCK_THREAD_CPUTIME_ID).
double thread_cpu_seconds();

// Seconds of wall clock (steady_clock) since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace sextant::io
