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

TEST_CASE("normal draws: moments and chi-square over equiprobable bins") {
  const RandomStream s(77, 3, Purpose::observation);
  constexpr int kDraws = 200000;
  constexpr int kBins = 40;
  std::array<int, kBins> bins{};
  double sum = 0.0, sum_sq = 0.0, sum_4 = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double x = s.normal(static_cast<std::uint32_t>(i));
    sum += x;
    sum_sq += x * x;
    sum_4 += x * x * x * x;
    // Probability integral transform: phi(x) is uniform if x is standard normal.
    auto bin = static_cast<int>(phi(x) * kBins);
    if (bin == kBins) bin = kBins - 1;
    ++bins[static_cast<std::size_t>(bin)];
  }
  const double mean = sum / kDraws;
  CHECK(std::fabs(mean) < 0.012);                       // ~5 standard errors
  CHECK(sum_sq / kDraws == doctest::Approx(1.0).epsilon(0.015));
  CHECK(sum_4 / kDraws == doctest::Approx(3.0).epsilon(0.05));  // kurtosis
  // 39 degrees of freedom: the 99.9% quantile is 72.05.
  CHECK(chi_square(bins, kDraws) < 72.05);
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
