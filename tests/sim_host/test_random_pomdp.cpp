// make_random_pomdp: reproducible, valid, rows uniform on the simplex,
// rewards in range, and exact through the text format.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "io/pomdp_file.hpp"
#include "io/random_pomdp.hpp"

using sextant::io::make_random_pomdp;
using sextant::io::PomdpTables;

namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  }
  return true;
}

bool same_tables(const PomdpTables& a, const PomdpTables& b) {
  return a.num_states == b.num_states && a.num_actions == b.num_actions && a.num_observations == b.num_observations &&
         std::bit_cast<std::uint64_t>(a.discount) == std::bit_cast<std::uint64_t>(b.discount) &&
         same_bits(a.transition, b.transition) && same_bits(a.observation, b.observation) &&
         same_bits(a.reward, b.reward) && same_bits(a.initial_belief, b.initial_belief);
}

}  // namespace

TEST_CASE("the same arguments give the same tables and the same text") {
  const PomdpTables a = make_random_pomdp(7, 3, 4, 42, 0.9, -2.0, 5.0);
  const PomdpTables b = make_random_pomdp(7, 3, 4, 42, 0.9, -2.0, 5.0);
  CHECK(same_tables(a, b));
  CHECK(sextant::io::write_cassandra_pomdp(a) == sextant::io::write_cassandra_pomdp(b));
}

TEST_CASE("different seeds give different problems") {
  const PomdpTables a = make_random_pomdp(5, 2, 3, 1);
  const PomdpTables b = make_random_pomdp(5, 2, 3, 2);
  CHECK(!same_bits(a.transition, b.transition));
  CHECK(!same_bits(a.observation, b.observation));
  CHECK(!same_bits(a.reward, b.reward));
  // The three tables draw from separate streams: T and O rows of equal length differ.
  const PomdpTables square = make_random_pomdp(4, 2, 4, 9);
  CHECK(!same_bits(square.transition, square.observation));
}

TEST_CASE("every problem is valid, rows sum to 1, rewards lie in range") {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const int S = 1 + static_cast<int>(seed % 9), A = 1 + static_cast<int>(seed % 4),
              Z = 1 + static_cast<int>(seed % 6);
    const double rmin = -10.0 + static_cast<double>(seed % 7), rmax = rmin + static_cast<double>(seed % 3);
    const PomdpTables m = make_random_pomdp(S, A, Z, seed, 0.95, rmin, rmax);
    INFO("seed " << seed);
    const sextant::TabularPomdp v = m.view();
    REQUIRE(sextant::validate(v, 1e-12) == sextant::Status::ok);
    CHECK(v.discount == doctest::Approx(0.95));
    for (double r : m.reward) {
      CHECK(r >= rmin);
      CHECK(r <= rmax);
    }
    for (double p : m.initial_belief) CHECK(p == doctest::Approx(1.0 / S));
  }
}

TEST_CASE("rows are uniform on the simplex: a coordinate of a 3-row is Beta(1, 2)") {
  // For Dirichlet(1,1,1): E[x^2] = 1/6 and P(x < 1/2) = 3/4. Normalised
  // uniforms (a common mistake) give about 0.144 and 0.83.
  const PomdpTables m = make_random_pomdp(3, 2000, 3, 7);
  double second_moment = 0.0;
  double below_half = 0.0;
  std::size_t n = 0;
  for (const std::vector<double>* table : {&m.transition, &m.observation}) {
    for (std::size_t row = 0; row < table->size() / 3; ++row) {
      for (std::size_t k = 0; k < 3; ++k) {
        const double x = (*table)[row * 3 + k];
        second_moment += x * x;
        below_half += x < 0.5 ? 1.0 : 0.0;
        ++n;
      }
    }
  }
  REQUIRE(n == 36000);
  CHECK(second_moment / static_cast<double>(n) == doctest::Approx(1.0 / 6.0).epsilon(0.03));
  CHECK(below_half / static_cast<double>(n) == doctest::Approx(0.75).epsilon(0.02));
}

TEST_CASE("a random problem survives write -> read exactly") {
  const PomdpTables m = make_random_pomdp(6, 3, 5, 123, 0.97, -1.0, 1.0);
  const PomdpTables back = sextant::io::parse_cassandra_pomdp(sextant::io::write_cassandra_pomdp(m), "random.pomdp");
  CHECK(same_tables(m, back));
}

TEST_CASE("degenerate but legal sizes: one state, one action, one observation") {
  const PomdpTables m = make_random_pomdp(1, 1, 1, 0, 1.0, 3.0, 3.0);
  CHECK(sextant::validate(m.view()) == sextant::Status::ok);
  CHECK(m.transition[0] == doctest::Approx(1.0));
  CHECK(m.reward[0] == doctest::Approx(3.0));
}

TEST_CASE("bad arguments are rejected") {
  CHECK_THROWS_AS(make_random_pomdp(0, 1, 1, 0), std::invalid_argument);
  CHECK_THROWS_AS(make_random_pomdp(1, 0, 1, 0), std::invalid_argument);
  CHECK_THROWS_AS(make_random_pomdp(1, 1, 0, 0), std::invalid_argument);
  CHECK_THROWS_AS(make_random_pomdp(sextant::io::kMaxStates + 1, 1, 1, 0), std::invalid_argument);
  CHECK_THROWS_AS(make_random_pomdp(50000, 100, 1, 0), std::invalid_argument);  // 2.5e11 entries
  CHECK_THROWS_AS(make_random_pomdp(2, 1, 1, 0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(make_random_pomdp(2, 1, 1, 0, 1.5), std::invalid_argument);
  CHECK_THROWS_AS(make_random_pomdp(2, 1, 1, 0, 0.9, 1.0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(make_random_pomdp(2, 1, 1, 0, 0.9, 0.0, HUGE_VAL), std::invalid_argument);
  CHECK_THROWS_AS(make_random_pomdp(2, 1, 1, 0, 0.9, std::nan(""), 1.0), std::invalid_argument);
}
