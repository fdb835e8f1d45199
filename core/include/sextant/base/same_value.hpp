#pragma once
// x and y are the same double: neither is below the other. The equality of
// two computations that must agree to the last bit (the focused planner's
// bounds once they meet, a benchmark's or a test's two runs of one session),
// written without == so that -Wfloat-equal keeps catching the accidental
// ones. -0 and +0 are the same; a NaN is the same as anything, which no
// caller produces (the planners' values are finite).
namespace sextant {

constexpr bool same_value(double x, double y) { return !(x < y) && !(x > y); }

}  // namespace sextant
