// TigerModel is the Tiger of the table (test_models.hpp's make_tiger): the
// same rewards, transition and observation probabilities, log-likelihoods
// equal to the table's to the ulp; and it passes the conformance kit.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "same_value.hpp"
#include "sextant/model/conformance.hpp"
#include "sextant/tiger/tiger_model.hpp"
#include "test_models.hpp"

using namespace sextant;
using namespace sextant::tiger;

namespace {
TabularPomdpArrays<2, 3, 2> g_table;

// |x - y| within one ulp (the constants against this target's libm).
bool within_one_ulp(double x, double y) {
  const double inf = std::numeric_limits<double>::infinity();
  return !(x < std::nextafter(y, -inf)) && !(x > std::nextafter(y, inf));
}

// Bitwise-equal doubles (without tripping -Wfloat-equal).
using test::same;
}  // namespace

TEST_CASE("TigerModel has the table's rewards, discount and sizes") {
  test::make_tiger(g_table);
  const TigerModel m;
  CHECK(m.num_actions() == g_table.num_actions);
  CHECK(same(m.discount(), 0.95));
  CHECK(same(TigerModel(0.5).discount(), 0.5));
  for (int x = 0; x < 2; ++x) {
    for (int a = 0; a < 3; ++a) CHECK(same(m.reward(x, a), g_table.R(x, a)));
  }
  CHECK_FALSE(m.state_only_reward());
  CHECK(same(m.max_abs_reward(), 100.0));
}

TEST_CASE("TigerModel's log-likelihoods are the table's logarithms; other observations are impossible") {
  test::make_tiger(g_table);
  const TigerModel m;
  for (int x = 0; x < 2; ++x) {
    for (int a = 0; a < 3; ++a) {
      for (int z = 0; z < 2; ++z) {
        CAPTURE(x);
        CAPTURE(a);
        CAPTURE(z);
        CHECK(within_one_ulp(m.log_observation(z, x, a), std::log(g_table.O(a, x, z))));
      }
      CHECK(m.log_observation(2, x, a) == -std::numeric_limits<double>::infinity());
      CHECK(m.log_observation(-1, x, a) == -std::numeric_limits<double>::infinity());
    }
  }
}

TEST_CASE("TigerModel samples transitions and observations with the table's frequencies") {
  test::make_tiger(g_table);
  const TigerModel m;
  const RandomStream transition(7, 11, Purpose::transition), observation(7, 11, Purpose::observation);
  const int n = 20000;
  for (int x = 0; x < 2; ++x) {
    for (int a = 0; a < 3; ++a) {
      int next_left = 0, heard_left = 0;
      for (int i = 0; i < n; ++i) {
        const auto index = static_cast<std::uint32_t>(i);
        const int next = m.step(x, a, transition, index);
        next_left += next == kTigerLeft ? 1 : 0;
        heard_left += m.sample_observation(x, a, observation, index) == kHearLeft ? 1 : 0;
      }
      CAPTURE(x);
      CAPTURE(a);
      // Binomial standard deviations are at most 0.0036 at n = 20000: 0.015 is four of them.
      CHECK(std::fabs(next_left / static_cast<double>(n) - g_table.T(a, x, kTigerLeft)) < 0.015);
      CHECK(std::fabs(heard_left / static_cast<double>(n) - g_table.O(a, x, kHearLeft)) < 0.015);
    }
  }
}

TEST_CASE("TigerModel passes the conformance kit") {
  const TigerModel m;
  const int states[] = {kTigerLeft, kTigerRight};
  const model::ConformanceReport r = model::check_conformance(m, std::span<const int>(states));
  MESSAGE(r.message << " (" << r.comparisons << " comparisons)");
  CHECK(r.ok());
  CHECK(r.comparisons > 1000);
  // With a discount outside (0, 1] it does not.
  CHECK(model::check_conformance(TigerModel(0.0), std::span<const int>(states)).failed == model::Conformance::discount);
}
