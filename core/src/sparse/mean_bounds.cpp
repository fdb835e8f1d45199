#include "sextant/sparse/mean_bounds.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

#include "sextant/base/vector_clones.hpp"

namespace sextant::sparse {

namespace {

constexpr double kLowest = -708.0;  // exp_core's domain starts here; exp(-708) < 3.4e-308
constexpr double kLog2e = 1.4426950408889634;
constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
// ln 2 in two parts (fdlibm's): kLn2Hi has 33 significant bits, so k kLn2Hi
// is exact for |k| <= 1022, and x - k kLn2Hi is exact (Sterbenz).
constexpr double kLn2Hi = 6.93147180369123816490e-01;
constexpr double kLn2Lo = 1.90821492927058770002e-10;
constexpr double kUnitRoundoff = 1.1102230246251565e-16;  // 2^-53

// exp(x) for x in [kLowest, 0]: x = k ln 2 + r with |r| <= 0.347, e^r by
// its Taylor polynomial of degree 12 (remainder below |r|^13 / 13! e^|r| <
// 1e-15 relative), times 2^k built from its bits (k >= -1021: normal).
// Every operation is a plain IEEE one: -ffp-contract=off, no fast-math.
inline double exp_core(double x) {
  const double t = x * kLog2e + kShift;
  const double k = t - kShift;
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  double p = 1.0 / 479001600.0;  // 1/12!
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  const std::int64_t ki = std::bit_cast<std::int64_t>(t) - std::bit_cast<std::int64_t>(kShift);
  const double scale = std::bit_cast<double>(static_cast<std::uint64_t>(ki + 1023) << 52);
  return p * scale;
}

// exp_bounded's value: x below kLowest (or NaN) gives 0, and the core never
// sees it (its integer part would leave the exponent's range).
inline double exp_or_zero(double x) {
  const bool inside = x >= kLowest;
  const double e = exp_core(inside ? x : kLowest);
  return inside ? e : 0.0;
}

}  // namespace

double exp_bounded(double x) { return exp_or_zero(x > 0.0 ? 0.0 : x); }

SEXTANT_VECTOR_CLONES
MeanBounds posterior_mean_bounds(const double* log_weights, double top, const double* values, std::size_t n) {
  // Eight partial sums of each kind, so that the loops run on vectors; the
  // order of the additions is this function's own, which the error bound
  // allows (it holds for any order).
  constexpr std::size_t kLanes = 8;
  constexpr std::size_t kChunk = 64;
  double weighted[kLanes] = {}, total[kLanes] = {}, largest[kLanes] = {};
  double w[kChunk];
  for (std::size_t base = 0; base < n; base += kChunk) {
    const std::size_t len = n - base < kChunk ? n - base : kChunk;
    for (std::size_t i = 0; i < len; ++i) w[i] = exp_or_zero(log_weights[base + i] - top);  // NaN: 0
    std::size_t i = 0;
    for (; i + kLanes <= len; i += kLanes) {
      for (std::size_t l = 0; l < kLanes; ++l) {
        const double v = values[base + i + l];
        weighted[l] += w[i + l] * v;
        total[l] += w[i + l];
        const double a = std::fabs(v);
        largest[l] = a > largest[l] ? a : largest[l];
      }
    }
    for (std::size_t l = 0; i < len; ++i, ++l) {
      const double v = values[base + i];
      weighted[l] += w[i] * v;
      total[l] += w[i];
      const double a = std::fabs(v);
      largest[l] = a > largest[l] ? a : largest[l];
    }
  }
  double s = 0.0, t = 0.0, m = 0.0;
  for (std::size_t l = 0; l < kLanes; ++l) {
    s += weighted[l];
    t += total[l];
    m = largest[l] > m ? largest[l] : m;
  }
  const double mean = s / t;
  // Both computations' rounding (each within (2n + 1) u max|v|) and their
  // exps' (each mean within 2 delta max|v| of the exact weights' one),
  // times four: the header's analysis.
  const double nd = static_cast<double>(n);
  const double half = (16.0 * nd * kUnitRoundoff + 8.0 * (kExpRelativeError + kLibraryExpError)) * m + 1e-300;
  return {mean - half, mean + half};
}

}  // namespace sextant::sparse
