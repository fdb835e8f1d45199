#pragma once
// One sparse planner's result against another's, field by field and bit for
// bit (the thread-count equality tests: a planner on workers must return
// exactly what the serial planner returns).
#include <doctest/doctest.h>

#include "same_value.hpp"
#include "sextant/sparse/sparse_types.hpp"

namespace sextant::test {

template <int A>
void check_same_result(const sparse::SparseResult<A>& expected, const sparse::SparseResult<A>& got) {
  CHECK(got.status == expected.status);
  CHECK(got.outcome == expected.outcome);
  CHECK(got.action == expected.action);
  CHECK(got.certified == expected.certified);
  CHECK(got.iterations == expected.iterations);
  CHECK(got.original_nodes == expected.original_nodes);
  CHECK(got.total_nodes == expected.total_nodes);
  CHECK(got.stored_nodes == expected.stored_nodes);
  CHECK(got.pool_exhausted == expected.pool_exhausted);
  CHECK(same(got.regret_bound, expected.regret_bound));
  CHECK(got.num_actions == expected.num_actions);
  for (int a = 0; a < expected.num_actions; ++a) {
    CAPTURE(a);
    CHECK(same(got.q[a], expected.q[a]));
    CHECK(same(got.ub[a], expected.ub[a]));
    CHECK(same(got.lb[a], expected.lb[a]));
  }
}

}  // namespace sextant::test
