#pragma once
// exp, log and the normal distribution function by plain IEEE arithmetic in
// a fixed order, for the sensor tables of models (RockSample's efficiency,
// Laser Tag's reading distributions): the particle weights must be the same
// bits on x86, aarch64 and the Cortex-M7, and the targets' libm
// implementations of exp, log and erf are not (they may differ by an ulp).
// Only construction calls these; the planners read the tables. std::sqrt and
// std::frexp are exact on every IEEE target, so they may be used.
#include <cmath>
#include <limits>

namespace sextant::portable {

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

// e^u for u <= 0: halved until |u| <= 1, then squared back (each squaring
// costs at most an ulp; u >= -40 needs six).
inline double exp_nonpositive(double u) {
  if (u < -1.0) {
    const double half = exp_nonpositive(u * 0.5);
    return half * half;
  }
  return exp_small(u);
}

// Phi(z), the standard normal distribution function, for z <= 0 (the lower
// tail, where the relative accuracy matters: it is what bucket probabilities
// are differences of). With t = -z / sqrt 2, Phi(z) = erfc(t) / 2: for t < 2
// erfc = 1 - erf by erf's Taylor series (terms below 1e-17 after 60; at t = 2
// the largest term is about 6, so about 1e-15 absolute); beyond, erfc's
// continued fraction e^(-t^2) / sqrt(pi) / (t + (1/2) / (t + 1 / (t + (3/2) /
// (t + ...)))), 60 levels evaluated from the bottom (converged to an ulp for
// t >= 2).
inline double normal_cdf_nonpositive(double z) {
  constexpr double kInvSqrtPi = 0.5641895835477563;  // 1 / sqrt(pi)
  if (z > 0.0) z = 0.0;
  const double t = -z / std::sqrt(2.0);
  if (t < 2.0) {
    double term = t, sum = t;  // term_n = (-1)^n t^(2n+1) / n!
    for (int n = 1; n < 60; ++n) {
      term = -term * t * t / static_cast<double>(n);
      sum += term / static_cast<double>(2 * n + 1);
    }
    return 0.5 * (1.0 - 2.0 * kInvSqrtPi * sum);
  }
  double fraction = t;
  for (int k = 60; k >= 1; --k) fraction = t + (0.5 * static_cast<double>(k)) / fraction;
  return 0.5 * exp_nonpositive(-t * t) * kInvSqrtPi / fraction;
}

}  // namespace sextant::portable
