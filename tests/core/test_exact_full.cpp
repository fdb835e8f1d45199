// The full exact planner: the published Tiger values pin the conventions of
// docs/algorithm.md section 1 (depth, discount, last decision).
#include <doctest/doctest.h>

#include "alloc_guard.hpp"
#include "sextant/pomdp/exact_full.hpp"
#include "test_models.hpp"

using namespace sextant;

namespace {
TabularPomdpArrays<8, 4, 4> g_model;
double g_workspace[exact::full_workspace_doubles(8, 6)];
}  // namespace

TEST_CASE("Tiger: Q*(b0, listen) matches docs/algorithm.md for L = 1..5") {
  test::make_tiger(g_model);
  const TabularPomdp m = g_model.view();
  REQUIRE(validate(m) == Status::ok);
  const double expected[] = {-1.95, 2.3098, 1.79554421875, 2.763096193125, 4.428531315};
  for (int depth = 1; depth <= 5; ++depth) {
    double q[3] = {};
    test::AllocationGuard guard;
    REQUIRE(exact::solve_full(m, depth, q, g_workspace) == Status::ok);
    CHECK(guard.allocations() == 0);
    CAPTURE(depth);
    // docs/algorithm.md gives L = 5 to ten significant digits (4.428531315017...).
    CHECK(q[0] == doctest::Approx(expected[depth - 1]).epsilon(1e-10));
    // Opening a door blind is worse than listening at every horizon here.
    CHECK(q[1] < q[0]);
    CHECK(q[2] == doctest::Approx(q[1]).epsilon(1e-12));  // symmetric problem
  }
}

TEST_CASE("depth 0 is the immediate reward") {
  test::make_tiger(g_model);
  double q[3] = {};
  REQUIRE(exact::solve_full(g_model.view(), 0, q, g_workspace) == Status::ok);
  CHECK(q[0] == doctest::Approx(-1.0));
  CHECK(q[1] == doctest::Approx(-45.0));
}

TEST_CASE("a workspace or output that is too small is refused") {
  test::make_tiger(g_model);
  double q[3] = {};
  double tiny[2] = {};
  CHECK(exact::solve_full(g_model.view(), 3, q, tiny) == Status::invalid_argument);
  CHECK(exact::solve_full(g_model.view(), 3, std::span<double>(q, 2), g_workspace) == Status::invalid_argument);
  CHECK(exact::solve_full(g_model.view(), -1, q, g_workspace) == Status::invalid_argument);
}

TEST_CASE("the min recursion is below the max recursion") {
  test::make_random(g_model, 4, 3, 3, 11, 0.9);
  const TabularPomdp m = g_model.view();
  for (int a = 0; a < 3; ++a) {
    const double hi = exact::original_action_value(m, m.initial_belief, a, 0, 3, exact::Op::max, g_workspace);
    const double lo = exact::original_action_value(m, m.initial_belief, a, 0, 3, exact::Op::min, g_workspace);
    CHECK(lo <= hi);
  }
}
