// LightDark1D has POMDPModels.jl's values: the rewards of declaring in and
// out of |y| < 1, free steps, the absorbing end state, sigma(y) and the
// Gaussian reading's likelihood; its readings have the stated mean and
// spread; and it passes the conformance kit, with and without the terminal
// value.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "same_value.hpp"
#include "sextant/lightdark/lightdark1d.hpp"
#include "sextant/model/conformance.hpp"

using namespace sextant;
using namespace sextant::lightdark;

namespace {
using test::same;
LightDarkState at(double y, int done = 0) { return LightDarkState{y, done, 0}; }
}  // namespace

TEST_CASE("LightDark1D: sizes, discount and rewards as POMDPModels.jl's LightDark1D()") {
  const LightDark1D m;
  CHECK(m.num_actions() == 3);
  CHECK(same(m.discount(), 0.9));
  CHECK(same(m.max_abs_reward(), 10.0));
  CHECK_FALSE(m.state_only_reward());
  // Declaring: +10 strictly inside |y| < 1, -10 on the boundary and outside.
  CHECK(same(m.reward(at(0.0), kDeclare), 10.0));
  CHECK(same(m.reward(at(-0.999), kDeclare), 10.0));
  CHECK(same(m.reward(at(0.999), kDeclare), 10.0));
  CHECK(same(m.reward(at(1.0), kDeclare), -10.0));
  CHECK(same(m.reward(at(-1.0), kDeclare), -10.0));
  CHECK(same(m.reward(at(5.0), kDeclare), -10.0));
  // Steps are free; the end state pays nothing under any action.
  for (const double y : {-3.0, 0.0, 0.5, 5.0}) {
    CHECK(same(m.reward(at(y), kLeft), 0.0));
    CHECK(same(m.reward(at(y), kRight), 0.0));
    for (int a = 0; a < 3; ++a) CHECK(same(m.reward(at(y, 1), a), 0.0));
  }
}

TEST_CASE("LightDark1D: deterministic unit steps, declaring ends in an absorbing state") {
  const LightDark1D m;
  const RandomStream s(1, 7, Purpose::transition);
  CHECK(same(m.step(at(2.5), kLeft, s, 0).y, 1.5));
  CHECK(same(m.step(at(2.5), kRight, s, 3).y, 3.5));
  const LightDarkState d = m.step(at(0.25), kDeclare, s, 0);
  CHECK(d.done == 1);
  CHECK(same(d.y, 0.25));
  CHECK(LightDark1D::done(d));
  for (int a = 0; a < 3; ++a) {
    const LightDarkState e = m.step(d, a, s, 5);
    CHECK(e.done == 1);
    CHECK(same(e.y, 0.25));
  }
}

TEST_CASE("LightDark1D: sigma(y) = |y - 5| / sqrt(2) + 0.01 and the Gaussian log-likelihood") {
  const LightDark1D m;
  CHECK(same(light_sigma(5.0), 0.01));
  CHECK(std::fabs(light_sigma(2.0) - (3.0 / std::sqrt(2.0) + 0.01)) < 1e-15);
  CHECK(std::fabs(light_sigma(8.0) - light_sigma(2.0)) < 1e-15);
  for (const double y : {-2.0, 0.0, 4.9, 5.0, 7.0}) {
    for (const double z : {-1.0, 0.3, 5.0}) {
      const double s = light_sigma(y);
      const double expected = -0.5 * ((z - y) / s) * ((z - y) / s) - std::log(s * std::sqrt(2.0 * std::numbers::pi));
      CAPTURE(y);
      CAPTURE(z);
      CHECK(std::fabs(m.log_observation(z, at(y), kRight) - expected) < 1e-12 * (1.0 + std::fabs(expected)));
    }
  }
  CHECK(m.log_observation(std::numeric_limits<double>::quiet_NaN(), at(0.0), kLeft) ==
        -std::numeric_limits<double>::infinity());
}

TEST_CASE("LightDark1D: readings have mean y and spread sigma(y)") {
  const LightDark1D m;
  for (const double y : {0.0, 3.0, 5.0}) {
    const RandomStream s(11, 3, Purpose::observation);
    constexpr int kDraws = 20000;
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < kDraws; ++i) {
      const double z = m.sample_observation(at(y), kLeft, s, static_cast<std::uint32_t>(i));
      sum += z;
      sum2 += z * z;
    }
    const double mean = sum / kDraws;
    const double sd = std::sqrt(sum2 / kDraws - mean * mean);
    const double sigma = light_sigma(y);
    CAPTURE(y);
    CHECK(std::fabs(mean - y) < 4.0 * sigma / std::sqrt(double{kDraws}));
    CHECK(std::fabs(sd / sigma - 1.0) < 0.03);
  }
}

TEST_CASE("LightDark1D's terminal value is the known-position value 10 * 0.9^steps home") {
  const LightDark1DWithTerminalValue m;
  CHECK(steps_home(0.0) == 0);
  CHECK(steps_home(0.99) == 0);
  CHECK(steps_home(1.0) == 1);
  CHECK(steps_home(-2.5) == 2);
  CHECK(steps_home(1e300) == kMaxStepsHome);
  CHECK(same(m.terminal_value(at(0.5)), 10.0));
  CHECK(std::fabs(m.terminal_value(at(3.2)) - 10.0 * 0.9 * 0.9 * 0.9) < 1e-12);
  CHECK(same(m.terminal_value(at(0.5, 1)), 0.0));
  // Within the range the focused planner bounds unexpanded subtrees by.
  const model::ValueRange range = m.terminal_value_range();
  for (double y = -40.0; y <= 40.0; y += 0.25) {
    for (const int done : {0, 1}) {
      CHECK(range.lo <= m.terminal_value(at(y, done)));
      CHECK(m.terminal_value(at(y, done)) <= range.hi);
    }
  }
}

TEST_CASE("LightDark1D passes the conformance kit, with and without the terminal value") {
  // So the kit also checks the split likelihood against log_observation.
  static_assert(model::HasLikelihoodTerms<LightDark1D> && model::HasLikelihoodTerms<LightDark1DWithTerminalValue>);
  const LightDarkState states[] = {at(-4.0), at(-1.0), at(-0.5), at(0.0), at(0.999),  at(1.0),
                                   at(2.0),  at(4.99), at(5.0),  at(9.0), at(0.3, 1), at(6.0, 1)};
  const model::ConformanceReport r = model::check_conformance(LightDark1D{}, std::span<const LightDarkState>(states));
  INFO(r.message);
  CHECK(r.ok());
  const model::ConformanceReport t =
      model::check_conformance(LightDark1DWithTerminalValue{}, std::span<const LightDarkState>(states));
  INFO(t.message);
  CHECK(t.ok());
}
