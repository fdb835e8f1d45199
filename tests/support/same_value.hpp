#pragma once
// Two doubles the tests expect to agree to the last bit (sextant::same_value:
// equal as doubles, with -0 == 0), without doctest's tolerance (Approx) or
// -Wfloat-equal's complaint about ==.
#include "sextant/base/same_value.hpp"

namespace sextant::test {

inline bool same(double x, double y) { return same_value(x, y); }

}  // namespace sextant::test
