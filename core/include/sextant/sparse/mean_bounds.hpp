#pragma once
// Bounds on a leaf's posterior mean without the library's exp
// (docs/algorithm.md section 10): an interval that holds the value the
// sparse planners compute for it, for the focused planner's certificate.
//
// The planners weigh a leaf's particles by std::exp(lw - top) and average in
// order: sum_m w_m v_m / sum_m w_m. That exp is most of an exact leaf's cost,
// and a vector exp cannot reproduce its doubles. But a certificate needs
// bounds, not the doubles: posterior_mean_bounds computes the same mean with
// an exp of known accuracy, on vectors, and widens it by more than both
// computations' errors together:
//   - exp_bounded: range reduction x = k ln 2 + r (Cody-Waite, exact for
//     x >= -708) and the Taylor polynomial of degree 12 on |r| <= 0.347:
//     truncation below 1e-15 and rounding below 1e-14, relative, so below
//     kExpRelativeError; 0 below -708, where exp itself is below 1e-307;
//   - the library's exp is within a few ulps (kLibraryExpError);
//   - a weighted mean moves by at most 2 delta max|v| when its weights move
//     by a relative delta, and each computation's mean, with its two sums of
//     n terms and a division, rounds by at most (2n + 1) u max|v|.
// So the planners' mean lies within ((4n + 2) u + 2 (kExpRelativeError +
// kLibraryExpError)) max|v| of this one, and the interval's half-width is
// four times that (docs/algorithm.md section 10). tests/core/
// test_mean_bounds.cpp checks exp_bounded against std::exp and the interval
// against the planners' mean.
#include <cstddef>

namespace sextant::sparse {

inline constexpr double kExpRelativeError = 1e-13;  // exp_bounded, with a margin of 5 over the analysis
inline constexpr double kLibraryExpError = 1e-15;   // glibc and newlib: a few ulps

struct MeanBounds {
  double lo = 0.0;
  double hi = 0.0;
};

// exp(x) for x <= 0 within a relative kExpRelativeError, or 0 for x < -708
// (and for -infinity); x must not be NaN. Scalar, for tests and callers
// outside the vector loop.
double exp_bounded(double x);

// [lo, hi] holding fl(sum_m w_m v_m) / fl(sum_m w_m), both sums in order of
// m, with w_m = std::exp(log_weights[m] - top) (0 for a NaN log weight), for
// 0 < n, n <= 65536 and a finite top >= every log weight, the way
// SparseEngine computes a leaf.
MeanBounds posterior_mean_bounds(const double* log_weights, double top, const double* values, std::size_t n);

}  // namespace sextant::sparse
