// The focused planner's leaf bounds (sparse/mean_bounds.hpp): exp_bounded
// against the library's exp, and posterior_mean_bounds against the mean the
// sparse planners compute, the way SparseEngine computes it.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "sextant/base/random.hpp"
#include "sextant/sparse/mean_bounds.hpp"

using sextant::Purpose;
using sextant::RandomStream;
using sextant::sparse::exp_bounded;
using sextant::sparse::kExpRelativeError;
using sextant::sparse::MeanBounds;
using sextant::sparse::posterior_mean_bounds;

namespace {

// SparseEngine::leaf_from_log_weights for a state-only reward.
double planners_mean(const double* lw, double top, const double* v, std::size_t n) {
  double weighted = 0.0, total = 0.0;
  for (std::size_t m = 0; m < n; ++m) {
    const double w = std::isnan(lw[m]) ? 0.0 : std::exp(lw[m] - top);
    total += w;
    weighted += w * v[m];
  }
  return weighted / total;
}

}  // namespace

TEST_CASE("exp_bounded is within its stated error of the library's exp") {
  // The analysis gives 1e-14 or better; the stated bound has a margin of 5.
  double worst = 0.0;
  const RandomStream draws(3, 1, Purpose::generic);
  for (std::uint32_t i = 0; i < 200000; ++i) {
    const double u = draws.uniform(i);
    // Half spread over the whole domain, half near 0, where leaf weights are.
    const double x = i % 2 == 0 ? -708.0 * u : -12.0 * u;
    const double e = std::exp(x);
    const double err = std::fabs(exp_bounded(x) - e) / e;
    worst = err > worst ? err : worst;
  }
  // Near the range reduction's switch points x = (k + 1/2) ln 2.
  for (int k = -1021; k < 0; ++k) {
    for (const double d : {-1e-12, 0.0, 1e-12}) {
      const double x = (k + 0.5) * 0.6931471805599453 + d;
      const double e = std::exp(x);
      const double err = std::fabs(exp_bounded(x) - e) / e;
      worst = err > worst ? err : worst;
    }
  }
  MESSAGE("largest relative error ", worst);
  CHECK(worst < kExpRelativeError / 5.0);
  CHECK(exp_bounded(0.0) == 1.0);
  CHECK(exp_bounded(-708.5) == 0.0);
  CHECK(exp_bounded(-std::numeric_limits<double>::infinity()) == 0.0);
}

TEST_CASE("posterior_mean_bounds hold the planners' mean, and are narrow") {
  constexpr std::size_t kMax = 200;
  const double spreads[] = {0.1, 1.0, 5.0, 30.0, 400.0};
  const double scales[] = {1e-3, 1.0, 60.0, 5e4};
  std::array<double, kMax> lw{}, v{};
  int checked = 0;
  for (std::uint32_t trial = 0; trial < 4000; ++trial) {
    const RandomStream draws(11, trial, Purpose::generic);
    const std::size_t n = 1 + static_cast<std::size_t>(draws.uniform(0) * kMax) % kMax;
    const double spread = spreads[trial % 5];
    const double scale = scales[(trial / 5) % 4];
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t m = 0; m < n; ++m) {
      const auto at = static_cast<std::uint32_t>(3 * m + 1);
      lw[m] = spread * draws.normal(at);
      if (m > 0 && trial % 7 == 0 && draws.uniform(at + 1) < 0.2) lw[m] = -std::numeric_limits<double>::infinity();
      if (m > 0 && trial % 13 == 0 && draws.uniform(at + 1) < 0.2) lw[m] = std::numeric_limits<double>::quiet_NaN();
      // Rewards of mixed sign, so that the sums cancel.
      v[m] = scale * (draws.uniform(at + 2) - 0.3);
      top = lw[m] > top ? lw[m] : top;
    }
    const double exact = planners_mean(lw.data(), top, v.data(), n);
    const MeanBounds b = posterior_mean_bounds(lw.data(), top, v.data(), n);
    CHECK_MESSAGE((b.lo <= exact && exact <= b.hi), "trial ", trial, " n ", n);
    CHECK(b.hi - b.lo <= 1e-10 * (1.0 + scale));
    ++checked;
  }
  CHECK(checked == 4000);
}
