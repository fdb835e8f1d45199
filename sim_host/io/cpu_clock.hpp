#pragma once
// The CPU time of the calling thread: what every benchmark reports next to
// wall time, because other load on a shared machine does not inflate it.
namespace sextant::io {

// CPU time of the calling thread, in seconds (CLOCK_THREAD_CPUTIME_ID).
double thread_cpu_seconds();

}  // namespace sextant::io
