// ParticleBelief: log-sum-exp normalisation without underflow, the effective
// sample size, systematic resampling, and recovery (reported) when every
// weight vanishes.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "alloc_guard.hpp"
#include "sextant/sparse/particle_belief.hpp"

using sextant::Purpose;
using sextant::RandomStream;
using sextant::Status;
using sextant::sparse::ParticleBelief;

TEST_CASE("normalisation survives log-weights far below the double range") {
  ParticleBelief<int, 8> b;
  b.set_size(3);
  for (int i = 0; i < 3; ++i) b.state(static_cast<std::size_t>(i)) = i;
  // exp(-2000) underflows to 0; the ratios 1 : e^-1 : e^-2 must survive.
  b.set_log_weight(0, -2000.0);
  b.set_log_weight(1, -2001.0);
  b.set_log_weight(2, -2002.0);
  REQUIRE(b.normalise() == Status::ok);
  const double z = 1.0 + std::exp(-1.0) + std::exp(-2.0);
  CHECK(b.weight(0) == doctest::Approx(1.0 / z));
  CHECK(b.weight(1) == doctest::Approx(std::exp(-1.0) / z));
  CHECK(b.weight(2) == doctest::Approx(std::exp(-2.0) / z));
  CHECK(b.log_weight(0) == doctest::Approx(-std::log(z)));
}

TEST_CASE("effective sample size: N for equal weights, 1 for a single survivor") {
  ParticleBelief<int, 10> b;
  b.set_size(10);
  for (std::size_t i = 0; i < 10; ++i) b.set_log_weight(i, 0.0);
  REQUIRE(b.normalise() == Status::ok);
  CHECK(b.effective_sample_size() == doctest::Approx(10.0));
  for (std::size_t i = 0; i < 10; ++i) b.set_log_weight(i, i == 3 ? 0.0 : -std::numeric_limits<double>::infinity());
  REQUIRE(b.normalise() == Status::ok);
  CHECK(b.effective_sample_size() == doctest::Approx(1.0));
  CHECK(b.weight(3) == doctest::Approx(1.0));
}

TEST_CASE("every weight vanished: reset to equal weights and reported") {
  ParticleBelief<int, 4> b;
  b.set_size(4);
  for (std::size_t i = 0; i < 4; ++i) b.set_log_weight(i, -std::numeric_limits<double>::infinity());
  CHECK(b.normalise() == Status::numerical_failure);
  for (std::size_t i = 0; i < 4; ++i) CHECK(b.weight(i) == doctest::Approx(0.25));
  b.set_log_weight(0, std::numeric_limits<double>::quiet_NaN());
  b.set_log_weight(1, std::numeric_limits<double>::quiet_NaN());
  b.set_log_weight(2, std::numeric_limits<double>::quiet_NaN());
  b.set_log_weight(3, std::numeric_limits<double>::quiet_NaN());
  CHECK(b.normalise() == Status::numerical_failure);
  // A NaN among finite weights counts as weight zero.
  b.set_log_weight(0, std::numeric_limits<double>::quiet_NaN());
  b.set_log_weight(1, 0.0);
  b.set_log_weight(2, 0.0);
  b.set_log_weight(3, 0.0);
  CHECK(b.normalise() == Status::ok);
  CHECK(b.weight(0) == doctest::Approx(0.0));
  CHECK(b.weight(1) == doctest::Approx(1.0 / 3.0));
}

TEST_CASE("systematic resampling keeps the expected copy counts and allocates nothing") {
  // Weights 0.5, 0.25, 0.125, 0.125 over 8 particles' worth (n = 4 here):
  // systematic resampling gives floor or ceil of n * w copies.
  ParticleBelief<int, 4> b;
  b.set_size(4);
  const double w[4] = {0.5, 0.25, 0.125, 0.125};
  for (std::size_t i = 0; i < 4; ++i) {
    b.state(i) = static_cast<int>(i);
    b.set_log_weight(i, std::log(w[i]));
  }
  REQUIRE(b.normalise() == Status::ok);
  for (std::uint32_t trial = 0; trial < 50; ++trial) {
    ParticleBelief<int, 4> c = b;
    {
      sextant::test::AllocationGuard guard;
      c.resample_systematic(RandomStream(9, trial, Purpose::resample), 0);
      CHECK(guard.allocations() == 0);
    }
    int counts[4] = {};
    for (std::size_t i = 0; i < 4; ++i) ++counts[c.state(i)];
    CHECK(counts[0] == 2);
    CHECK(counts[1] == 1);
    CHECK(counts[2] + counts[3] == 1);
    CHECK(c.effective_sample_size() == doctest::Approx(4.0));
  }
}

namespace {

// Systematic resampling as a walk, the way its definition reads: the
// specification ParticleBelief::resample_systematic must reproduce slot for
// slot. Position k = offset + k / n goes to the first particle whose
// cumulative weight exceeds it (the last takes any beyond); extra copies,
// particle by particle, fill the emptied slots in increasing order.
template <std::size_t N>
std::array<int, N> resampled_by_walk(const ParticleBelief<int, N>& b, const RandomStream& stream) {
  const std::size_t n = b.size();
  const double nd = static_cast<double>(n);
  const double offset = stream.uniform(0) / nd;
  std::array<int, N> count{};
  std::size_t source = 0;
  double cumulative = b.weight(0);
  for (std::size_t k = 0; k < n; ++k) {
    const double position = offset + static_cast<double>(k) / nd;
    while (position >= cumulative && source + 1 < n) cumulative += b.weight(++source);
    ++count[source];
  }
  std::array<int, N> out{};
  for (std::size_t i = 0; i < n; ++i) out[i] = b.state(i);
  std::size_t hole = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (; count[i] > 1; --count[i]) {
      while (count[hole] > 0) ++hole;
      out[hole] = b.state(i);
      count[hole] = 1;
    }
  }
  return out;
}

}  // namespace

TEST_CASE("systematic resampling puts every copy where the walk does, on random weightings") {
  constexpr std::size_t kN = 64;
  const double spreads[] = {0.01, 0.5, 2.0, 8.0, 40.0};
  int resampled = 0;
  for (std::uint32_t trial = 0; trial < 3000; ++trial) {
    const RandomStream draws(77, trial, Purpose::generic);
    const std::size_t n = 1 + static_cast<std::size_t>(draws.uniform(0) * kN) % kN;
    const double spread = spreads[trial % 5];
    ParticleBelief<int, kN> b;
    b.set_size(n);
    for (std::size_t i = 0; i < n; ++i) {
      b.state(i) = static_cast<int>(i);
      const auto at = static_cast<std::uint32_t>(i);
      double lw = spread * draws.normal(1 + at);
      if (i > 0 && trial % 7 == 0 && draws.uniform(200 + at) < 0.3) lw = -std::numeric_limits<double>::infinity();
      if (trial % 11 == 0) lw = 0.0;  // equal weights: positions meet cumulative weights exactly
      b.set_log_weight(i, lw);
    }
    if (b.normalise() != Status::ok) continue;
    const RandomStream stream(5, trial, Purpose::resample);
    const std::array<int, kN> expected = resampled_by_walk(b, stream);
    ParticleBelief<int, kN> c = b;
    c.resample_systematic(stream, 0);
    ++resampled;
    bool same = true;
    for (std::size_t i = 0; i < n; ++i) same = same && c.state(i) == expected[i];
    CHECK_MESSAGE(same, "trial ", trial, " n ", n);
    CHECK(c.effective_sample_size() == doctest::Approx(static_cast<double>(n)));
  }
  CHECK(resampled == 3000);
}

TEST_CASE("resampling happens only below N/2 effective particles") {
  ParticleBelief<int, 6> b;
  b.set_size(6);
  for (std::size_t i = 0; i < 6; ++i) {
    b.state(i) = static_cast<int>(i);
    b.set_log_weight(i, 0.0);
  }
  REQUIRE(b.normalise() == Status::ok);
  CHECK_FALSE(b.resample_if_degenerate(RandomStream(1, 2, Purpose::resample), 0));
  for (std::size_t i = 0; i < 6; ++i) b.set_log_weight(i, i == 0 ? 0.0 : -10.0);
  REQUIRE(b.normalise() == Status::ok);
  CHECK(b.effective_sample_size() < 3.0);
  CHECK(b.resample_if_degenerate(RandomStream(1, 2, Purpose::resample), 0));
  for (std::size_t i = 0; i < 6; ++i) CHECK(b.state(i) == 0);
}
