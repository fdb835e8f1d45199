#pragma once
// Summaries the benchmark commands share.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

#include "io/cpu_clock.hpp"
#include "sextant/base/same_value.hpp"

namespace sextant::cli {

using io::seconds_since;

// The median of v (the mean of the middle two for an even count; 0 when empty).
inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The q-quantile of v (q in [0, 1]) by the nearest-rank rule: the smallest
// value with at least a fraction q of v at or below it, v's ceil(q n)-th
// smallest (0 when empty).
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[rank == 0 ? 0 : std::min(rank, v.size()) - 1];
}

// The sparse benchmarks' p90: the element at index min(n - 1, 9 n / 10) of v
// sorted (0 when empty). One above quantile(v, 0.9)'s rank when 10 divides n;
// kept so that the rows' p90 keep their meaning from run to run.
inline double p90_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, v.size() * 9 / 10)];
}

// The CPU's model name from /proc/cpuinfo ("unknown" elsewhere): the
// machine a benchmark reports it ran on.
inline std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown";
}

}  // namespace sextant::cli
