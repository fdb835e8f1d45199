#pragma once
// Two doubles the tests expect to agree to the last bit: equal as doubles,
// with -0 == 0, and without doctest's tolerance (Approx) or -Wfloat-equal's
// complaint about ==.
namespace sextant::test {

inline bool same(double x, double y) { return !(x < y) && !(x > y); }

}  // namespace sextant::test
