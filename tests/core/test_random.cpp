// The counter-based generator: purity, independence of streams, and the
// statistics of its uniform and Gaussian draws.
#include <doctest/doctest.h>

#include <array>
#include <cmath>

#include "sextant/base/random.hpp"

using sextant::Purpose;
using sextant::RandomStream;

namespace {

// Pearson's chi-square statistic of `counts` against equal expected counts.
template <std::size_t Bins>
double chi_square(const std::array<int, Bins>& counts, int total) {
  const double expected = static_cast<double>(total) / Bins;
  double stat = 0.0;
  for (int c : counts) stat += (c - expected) * (c - expected) / expected;
  return stat;
}

// Standard normal CDF.
double phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

}  // namespace

TEST_CASE("Philox4x32-10 matches the Random123 known-answer vectors") {
  // Known-answer tests from Random123's kat_vectors (philox4x32 10 rounds).
  using sextant::philox::philox4x32_10;
  const auto zero = philox4x32_10({0, 0, 0, 0}, 0, 0);
  CHECK(zero[0] == 0x6627e8d5u);
  CHECK(zero[1] == 0xe169c58du);
  CHECK(zero[2] == 0xbc57ac4cu);
  CHECK(zero[3] == 0x9b00dbd8u);
  const auto ones = philox4x32_10({0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu}, 0xffffffffu, 0xffffffffu);
  CHECK(ones[0] == 0x408f276du);
  CHECK(ones[1] == 0x41c83b0eu);
  CHECK(ones[2] == 0xa20bc7c6u);
  CHECK(ones[3] == 0x6d5451fdu);
  const auto pi = philox4x32_10({0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u}, 0xa4093822u, 0x299f31d0u);
  CHECK(pi[0] == 0xd16cfe09u);
  CHECK(pi[1] == 0x94fdccebu);
  CHECK(pi[2] == 0x5001e420u);
  CHECK(pi[3] == 0x24126ea1u);
}

TEST_CASE("a draw is a pure function of seed, key, purpose and index") {
  const RandomStream a(42, 7, Purpose::transition);
  const RandomStream b(42, 7, Purpose::transition);
  for (std::uint32_t i = 0; i < 100; ++i) CHECK(a.bits64(i) == b.bits64(i));
  // Any one coordinate changed gives a different stream.
  CHECK(a.bits64(0) != RandomStream(43, 7, Purpose::transition).bits64(0));
  CHECK(a.bits64(0) != RandomStream(42, 8, Purpose::transition).bits64(0));
  CHECK(a.bits64(0) != RandomStream(42, 7, Purpose::observation).bits64(0));
  CHECK(a.bits64(0) != a.bits64(1));
}

TEST_CASE("child keys differ by action and child index") {
  const std::uint64_t root = sextant::mix64(1);
  CHECK(sextant::child_key(root, 0, 1) != sextant::child_key(root, 1, 0));
  CHECK(sextant::child_key(root, 0, 0) != sextant::child_key(root, 0, 1));
  CHECK(sextant::child_key(root, 0, 0) != root);
}

TEST_CASE("uniform draws: range, moments and chi-square over 64 bins") {
  const RandomStream s(2024, 99, Purpose::generic);
  constexpr int kDraws = 200000;
  std::array<int, 64> bins{};
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double u = s.uniform(static_cast<std::uint32_t>(i));
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
    sum_sq += u * u;
    ++bins[static_cast<std::size_t>(u * 64.0)];
  }
  const double mean = sum / kDraws;
  const double var = sum_sq / kDraws - mean * mean;
  // Standard errors: mean 1/sqrt(12 n) ~ 6.5e-4; allow about 5 of them.
  CHECK(mean == doctest::Approx(0.5).epsilon(0.004));
  CHECK(var == doctest::Approx(1.0 / 12.0).epsilon(0.01));
  // 63 degrees of freedom: the 99.9% quantile is 103.4.
  CHECK(chi_square(bins, kDraws) < 103.4);
}

TEST_CASE("below(n) is uniform on 0..n-1") {
  const RandomStream s(5, 5, Purpose::generic);
  constexpr int kDraws = 70000;
  std::array<int, 7> bins{};
  for (int i = 0; i < kDraws; ++i) {
    const auto k = s.below(static_cast<std::uint32_t>(i), 7);
    REQUIRE(k < 7u);
    ++bins[k];
  }
  // 6 degrees of freedom: the 99.9% quantile is 22.46.
  CHECK(chi_square(bins, kDraws) < 22.46);
}

namespace {

// The statistics a Gaussian sampler must reproduce, over `draws` values of
// `draw(i)`: mean, variance, kurtosis, a 40-bin chi-square of phi(x), and the
// mass beyond the ziggurat's tail start r (drawn by the separate tail path).
template <typename Draw>
void check_standard_normal(Draw draw, int draws) {
  constexpr int kBins = 40;
  std::array<int, kBins> bins{};
  double sum = 0.0, sum_sq = 0.0, sum_4 = 0.0;
  int beyond_tail = 0, beyond_two = 0;
  for (int i = 0; i < draws; ++i) {
    const double x = draw(i);
    sum += x;
    sum_sq += x * x;
    sum_4 += x * x * x * x;
    if (std::fabs(x) > sextant::ziggurat::kTailStart) ++beyond_tail;
    if (std::fabs(x) > 2.0) ++beyond_two;
    // Probability integral transform: phi(x) is uniform if x is standard normal.
    auto bin = static_cast<int>(phi(x) * kBins);
    if (bin == kBins) bin = kBins - 1;
    ++bins[static_cast<std::size_t>(bin)];
  }
  const double n = draws;
  CHECK(std::fabs(sum / n) < 5.0 / std::sqrt(n));  // 5 standard errors
  CHECK(sum_sq / n == doctest::Approx(1.0).epsilon(0.015));
  CHECK(sum_4 / n == doctest::Approx(3.0).epsilon(0.05));  // kurtosis
  // 39 degrees of freedom: the 99.9% quantile is 72.05.
  CHECK(chi_square(bins, draws) < 72.05);
  // P(|x| > 2) = 0.0455; P(|x| > r) = 2.581e-4 (binomial, within ~5 sigma).
  const double p2 = 0.0455003, pt = std::erfc(sextant::ziggurat::kTailStart / std::sqrt(2.0));
  CHECK(std::fabs(beyond_two - p2 * n) < 5.0 * std::sqrt(p2 * n));
  CHECK(std::fabs(beyond_tail - pt * n) < 5.0 * std::sqrt(pt * n) + 1.0);
}

}  // namespace

TEST_CASE("the ziggurat's exp and log agree with libm to a few ulp") {
  namespace z = sextant::ziggurat::detail;
  for (double x = -40.0; x <= 40.0; x += 0.37) CHECK(z::exp(x) == doctest::Approx(std::exp(x)).epsilon(1e-14));
  for (double y = 1e-12; y < 1e6; y *= 1.9) CHECK(z::log(y) == doctest::Approx(std::log(y)).epsilon(1e-14).scale(1.0));
  CHECK(z::sqrt(2.0) == doctest::Approx(std::sqrt(2.0)).epsilon(1e-15));
}

TEST_CASE("the ziggurat's layers have equal area and close at the top") {
  const auto& t = sextant::ziggurat::kTables;
  const double v = sextant::ziggurat::kLayerArea;
  for (std::size_t i = 1; i + 1 < t.x.size() - 1; ++i)
    CHECK(t.x[i] * (t.f[i + 1] - t.f[i]) == doctest::Approx(v).epsilon(1e-9));
  CHECK(t.x[0] * t.f[1] == doctest::Approx(v).epsilon(1e-12));             // base strip: rectangle under f(r) + tail
  CHECK(t.x[255] * (1.0 - t.f[255]) == doctest::Approx(v).epsilon(1e-6));  // the top layer closes at f = 1
}

// 64 bits that select `layer`, a sign, and position u in [0, 1) of the layer's width.
std::uint64_t ziggurat_bits(unsigned layer, bool negative, double u) {
  const auto position = static_cast<std::uint64_t>(u * 9007199254740992.0);  // 53 bits
  return (position << 11) | (negative ? 0x100u : 0u) | layer;
}

TEST_CASE("the ziggurat's three paths: rectangle, wedge (accept and reject), tail") {
  namespace zig = sextant::ziggurat;
  const auto& t = zig::kTables;
  // Each case lists the words more() hands out; the draw must use exactly `used`.
  struct Feed {
    std::array<std::uint64_t, 4> words{};
    int used = 0;
    std::uint64_t operator()() { return words[static_cast<std::size_t>(used++)]; }
  };
  // Inside layer 100's inner rectangle: returned at once, no further bits.
  Feed none;
  const double inner = zig::normal(ziggurat_bits(100, true, 0.5), none);
  CHECK(none.used == 0);
  CHECK(inner == doctest::Approx(-0.5 * t.x[100]));
  // Layer 200 near its outer edge: x in the wedge, where f(x) < f(x[200]) + tiny.
  const double u_edge = 0.999;
  const double x_edge = u_edge * t.x[200];
  REQUIRE(x_edge > t.x[201]);
  // Height at the bottom of the wedge: under the curve, accepted with one more word.
  Feed low{{0, 0, 0, 0}};
  CHECK(zig::normal(ziggurat_bits(200, false, u_edge), low) == doctest::Approx(x_edge));
  CHECK(low.used == 1);
  // Height at the top of the wedge: above the curve, rejected; the next word restarts the draw.
  const std::uint64_t restart = ziggurat_bits(10, false, 0.25);
  Feed high{{~0ull, restart, 0, 0}};
  CHECK(zig::normal(ziggurat_bits(200, false, u_edge), high) == doctest::Approx(0.25 * t.x[10]));
  CHECK(high.used == 2);
  // Layer 0 beyond r: the tail, a value beyond r with two words per attempt.
  Feed tail{{0x8000000000000000ull, 0xFFFFFFFFFFFFF800ull, 0, 0}};  // t = ln 2 / r, y large: accepted
  const double x_tail = zig::normal(ziggurat_bits(0, true, 0.9999), tail);
  CHECK(x_tail == doctest::Approx(-(zig::kTailStart + std::log(2.0) / zig::kTailStart)));
  CHECK(tail.used == 2);
}

TEST_CASE("normal draws: moments, chi-square over equiprobable bins, tail mass") {
  const RandomStream s(77, 3, Purpose::observation);
  check_standard_normal([&](int i) { return s.normal(static_cast<std::uint32_t>(i)); }, 400000);
}

TEST_CASE("normal pairs: both halves standard normal and uncorrelated") {
  const RandomStream s(5, 19, Purpose::transition);
  check_standard_normal([&](int i) { return s.normal_pair(static_cast<std::uint32_t>(i))[0]; }, 200000);
  check_standard_normal([&](int i) { return s.normal_pair(static_cast<std::uint32_t>(i))[1]; }, 200000);
  double sxy = 0.0, sx2y2 = 0.0;
  constexpr int kDraws = 200000;
  for (int i = 0; i < kDraws; ++i) {
    const auto p = s.normal_pair(static_cast<std::uint32_t>(i));
    sxy += p[0] * p[1];
    sx2y2 += p[0] * p[0] * p[1] * p[1];
  }
  CHECK(std::fabs(sxy / kDraws) < 5.0 / std::sqrt(kDraws));
  CHECK(sx2y2 / kDraws == doctest::Approx(1.0).epsilon(0.03));  // independence, not only zero correlation
  // The first of a pair is the single draw of the same index.
  CHECK(s.normal_pair(7)[0] == s.normal(7));
}

TEST_CASE("derived sub-streams are uncorrelated with their parent") {
  const RandomStream parent(9, 11, Purpose::particle_pick);
  const RandomStream child = parent.derive(0, 1);
  constexpr int kDraws = 50000;
  double sxy = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const auto idx = static_cast<std::uint32_t>(i);
    sxy += (parent.uniform(idx) - 0.5) * (child.uniform(idx) - 0.5);
  }
  // Correlation estimate: standard error 1/sqrt(n) ~ 0.0045.
  CHECK(std::fabs(12.0 * sxy / kDraws) < 0.025);
}
