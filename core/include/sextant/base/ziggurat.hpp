#pragma once
// Standard normal draws by the ziggurat method (Marsaglia & Tsang, "The
// Ziggurat Method for Generating Random Variables", J. Stat. Softw. 2000, with
// 256 layers; the layer index and the value use disjoint bits, as Doornik,
// "An Improved Ziggurat Method to Generate Normal Random Samples", 2005,
// recommends).
//
// Why not Box-Muller: the planners' deepest level draws millions of Gaussian
// steps per session, and log + sqrt + sincos cost ~4x more than the ziggurat's
// table lookup, multiply and compare, which settles ~98.8% of draws. The
// method is exact (not an approximation): the rare remaining draws go through
// the wedge and tail tests.
//
// Why the hand-written exp/log: the tables are built at compile time (C++20
// has no constexpr <cmath>), and the wedge and tail tests use the same
// functions at run time, so a draw is bit-identical on x86, aarch64 and the
// Cortex-M7 whatever their libm does (only + - * / of IEEE doubles, compiled
// with -ffp-contract=off).
#include <array>
#include <bit>
#include <cstdint>

namespace sextant::ziggurat {

namespace detail {

inline constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2 split so k * kLn2Hi is exact
inline constexpr double kLn2Lo = 1.90821492927058770002e-10;

// e^x for x in about [-700, 700]: x = k ln 2 + t, |t| <= ln 2 / 2, Taylor to
// degree 17 (the remainder, 0.35^18 / 18!, is below 2^-53 relative).
constexpr double exp(double x) {
  const double inv_ln2 = 1.44269504088896338700;
  const double kd = x * inv_ln2;
  const long k = static_cast<long>(kd < 0.0 ? kd - 0.5 : kd + 0.5);
  const double t = (x - static_cast<double>(k) * kLn2Hi) - static_cast<double>(k) * kLn2Lo;
  double term = 1.0, sum = 1.0;
  for (int n = 1; n <= 17; ++n) {
    term = term * t / static_cast<double>(n);
    sum += term;
  }
  for (long i = 0; i < k; ++i) sum *= 2.0;
  for (long i = 0; i > k; --i) sum *= 0.5;
  return sum;
}

// ln y for y > 0: y = m 2^e with m in [1, 2), ln m = 2 atanh((m - 1) / (m + 1)).
constexpr double log(double y) {
  int e = 0;
  while (y >= 2.0) {
    y *= 0.5;
    ++e;
  }
  while (y < 1.0) {
    y *= 2.0;
    --e;
  }
  const double s = (y - 1.0) / (y + 1.0);  // in [0, 1/3)
  const double s2 = s * s;
  double power = s, sum = 0.0;
  for (int n = 1; n <= 61; n += 2) {
    sum += power / static_cast<double>(n);
    power *= s2;
  }
  return 2.0 * sum + static_cast<double>(e) * kLn2Hi + static_cast<double>(e) * kLn2Lo;
}

// sqrt(y), y >= 0, by Newton's iteration (compile time only: the tables).
constexpr double sqrt(double y) {
  if (!(y > 0.0)) return 0.0;
  double x = y > 1.0 ? y : 1.0;
  for (int i = 0; i < 200; ++i) {
    const double next = 0.5 * (x + y / x);
    if (!(next < x)) break;
    x = next;
  }
  return x;
}

constexpr double density(double x) { return exp(-0.5 * x * x); }  // unnormalised N(0, 1)

}  // namespace detail

inline constexpr int kLayers = 256;
inline constexpr double kTailStart = 3.6541528853610088;  // r: where the base layer's tail begins
inline constexpr double kLayerArea = 4.92867323399e-3;    // v: the area of every layer

// x[i]: right edge of layer i (x[0] = v / f(r), x[1] = r, ..., x[256] = 0); f[i] = f(x[i]).
struct Tables {
  std::array<double, kLayers + 1> x{};
  std::array<double, kLayers + 1> f{};
};

constexpr Tables make_tables() {
  Tables t;
  t.x[0] = kLayerArea / detail::density(kTailStart);
  t.x[1] = kTailStart;
  for (int i = 1; i < kLayers - 1; ++i) {
    const double height =
        kLayerArea / t.x[static_cast<std::size_t>(i)] + detail::density(t.x[static_cast<std::size_t>(i)]);
    t.x[static_cast<std::size_t>(i) + 1] = detail::sqrt(-2.0 * detail::log(height));
  }
  t.x[kLayers] = 0.0;
  for (std::size_t i = 0; i <= kLayers; ++i) t.f[i] = detail::density(t.x[i]);
  return t;
}

inline constexpr Tables kTables = make_tables();
static_assert(kTables.x[kLayers - 1] > 0.0 && kTables.x[kLayers - 1] < 0.3, "the layers must close at the top");

// Uniform on [0, 1) from the top 53 bits.
constexpr double unit(std::uint64_t bits) { return static_cast<double>(bits >> 11) * (1.0 / 9007199254740992.0); }

// The wedge test of layer i >= 1: is the point (x, height), x in
// [x[i+1], x[i]], height in [f[i], f[i+1]], under the curve? The answer of
// `height < density(x)`, usually without the exp: between the layer's corners
// the curve lies above its chord and below its tangents where it is concave
// (x < 1), and the reverse where it is convex (x > 1). A point clear of those
// lines by a margin far above their rounding errors (1e-12 of the layer's
// height; the lines and density() are good to a few ulps) is decided by
// them, the rest by density(); either way the decision is the exact test's,
// so draws are unchanged. Saves most of the exps, the slow path's main cost.
constexpr bool wedge_accepts(std::size_t i, double x, double height) {
  const double x0 = kTables.x[i + 1], x1 = kTables.x[i];  // x0 < x1
  const double f0 = kTables.f[i + 1], f1 = kTables.f[i];  // f0 > f1
  const double margin = 1e-12 * f0;
  const double chord = f0 + (f1 - f0) * ((x - x0) / (x1 - x0));
  const double tangent0 = f0 - x0 * f0 * (x - x0);  // f'(x) = -x f(x)
  const double tangent1 = f1 - x1 * f1 * (x - x1);
  if (x1 <= 1.0) {  // concave: chord <= f <= min(tangents)
    if (height < chord - margin) return true;
    if (height > (tangent0 < tangent1 ? tangent0 : tangent1) + margin) return false;
  } else if (x0 >= 1.0) {  // convex: max(tangents) <= f <= chord
    if (height > chord + margin) return false;
    if (height < (tangent0 > tangent1 ? tangent0 : tangent1) - margin) return true;
  }
  return height < detail::density(x);
}

// The draws that fall outside their layer's inner rectangle: the tail beyond
// r (layer 0) or the wedge under the curve, with fresh bits on rejection.
// Out of line: the fast path below stays small enough to inline everywhere.
template <typename MoreBits>
[[gnu::noinline]] constexpr double normal_outside_rectangle(std::uint64_t bits, MoreBits& more) {
  for (;;) {
    const std::size_t i = static_cast<std::size_t>(bits & 0xFFu);
    const bool negative = ((bits >> 8) & 1u) != 0;
    const double x = unit(bits) * kTables.x[i];
    if (x < kTables.x[i + 1]) return negative ? -x : x;
    if (i == 0) {  // the tail beyond r, by Marsaglia's exponential rejection
      double t = 0.0, y = 0.0;
      do {
        t = -detail::log(1.0 - unit(more())) / kTailStart;  // 1 - u in (0, 1]: finite log
        y = -detail::log(1.0 - unit(more()));
      } while (y + y < t * t);
      return negative ? -(kTailStart + t) : kTailStart + t;
    }
    // The wedge between the curve and the rectangle: accept under f.
    const double height = kTables.f[i] + unit(more()) * (kTables.f[i + 1] - kTables.f[i]);
    if (wedge_accepts(i, x, height)) return negative ? -x : x;
    bits = more();
  }
}

// The fast path of normal(): the draw of `bits` if it falls inside its
// layer's inner rectangle (`inside`), without branches, so that batches of
// draws vectorise (sparse/draws.hpp). The sign by flipping the sign bit: a
// branch on a random bit mispredicts half the time.
constexpr double rectangle_draw(std::uint64_t bits, bool& inside) {
  const std::size_t i = static_cast<std::size_t>(bits & 0xFFu);
  const double x = unit(bits) * kTables.x[i];
  inside = x < kTables.x[i + 1];
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) ^ ((bits & 0x100u) << 55));
}

// One standard normal from 64 random bits (bits 0-7: layer, bit 8: sign,
// bits 11-63: position in the layer). `more()` returns further independent
// 64-bit words; it is called only when the draw falls outside the layer's
// inner rectangle (about 1.2% of draws).
template <typename MoreBits>
constexpr double normal(std::uint64_t bits, MoreBits&& more) {
  bool inside = false;
  const double z = rectangle_draw(bits, inside);
  return inside ? z : normal_outside_rectangle(bits, more);
}

}  // namespace sextant::ziggurat
