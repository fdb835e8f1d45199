// ParticleBelief: log-sum-exp normalisation without underflow, the effective
// sample size, systematic resampling, and recovery (reported) when every
// weight vanishes.
#include <doctest/doctest.h>

#include <cmath>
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
