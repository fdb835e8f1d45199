#pragma once
// The worker counts the thread-count equality tests compare with the serial
// planner: 1, 2, 3 and 8, and the count SEXTANT_TEST_THREADS names when the
// build sets it (4 under qemu-aarch64: tests/core/CMakeLists.txt).
#include <cstddef>
#include <cstdlib>
#include <vector>

#include "sextant/threads/thread_pool.hpp"

namespace sextant::test {

inline std::vector<std::size_t> thread_counts() {
  std::vector<std::size_t> counts{1, 2, 3, 8};
  if (const char* extra = std::getenv("SEXTANT_TEST_THREADS")) {
    const long n = std::strtol(extra, nullptr, 10);
    if (n >= 1 && n <= static_cast<long>(threads::ThreadPool::kMaxWorkers))
      counts.push_back(static_cast<std::size_t>(n));
  }
  return counts;
}

}  // namespace sextant::test
