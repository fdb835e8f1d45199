#pragma once
// exp and log by plain IEEE arithmetic in a fixed order, for the sensor's
// efficiency table of RockSample: the particle weights must be the same bits on
// x86, aarch64 and the Cortex-M7, and the targets' libm implementations of exp
// and log are not (they may differ by an ulp). Only construction calls these;
// the planners read the tables. std::sqrt and std::frexp are exact on every
// IEEE target, so they may be used.
#include <cmath>
#include <limits>

namespace sextant::rocksample::portable {

inline constexpr double kLn2 = 0.6931471805599453;  // the double nearest to log 2

// e^u for |u| <= 1: the Taylor series to 30 terms (the remainder is below
// 1 / 31!, far under an ulp).
inline double exp_small(double u) {
  double term = 1.0, sum = 1.0;
  for (int k = 1; k <= 30; ++k) {
    term = term * u / static_cast<double>(k);
    sum += term;
  }
  return sum;
}

// 2^t for -1 <= t <= 0 (the efficiency's exponent -d / d0 with d <= d0 * 1).
// Larger |t| is split in halves so the series argument stays small.
inline double exp2_nonpositive(double t) {
  if (t < -1.0) {
    const double half = exp2_nonpositive(t * 0.5);
    return half * half;
  }
  return exp_small(t * kLn2);
}

// log x for x > 0 (-infinity at 0): x = m 2^e with m in [0.7, 1.4) (frexp
// and the doubling are exact), log m = 2 atanh(s), s = (m - 1) / (m + 1) with
// |s| < 0.18, by its series to 60 terms. log 1 is exactly 0 (m = 1, e = 0).
inline double log_positive(double x) {
  if (x <= 0.0) return -std::numeric_limits<double>::infinity();
  int e = 0;
  double m = std::frexp(x, &e);
  if (m < 0.7071067811865476) {
    m *= 2.0;
    --e;
  }
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  double power = s, sum = 0.0;
  for (int k = 0; k < 60; ++k) {
    sum += power / static_cast<double>(2 * k + 1);
    power *= s2;
  }
  return 2.0 * sum + static_cast<double>(e) * kLn2;
}

}  // namespace sextant::rocksample::portable
