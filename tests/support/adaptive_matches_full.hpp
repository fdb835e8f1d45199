#pragma once
// The adaptive sparse planner against the full one on the same samples, for a
// model with extra leaf options (frontier policies, a frontier family): at
// tau_Z (every node original) its bounds equal the full planner's values bit
// for bit, and refined from tau_O until nothing is left to switch they end
// there (to rounding: the sums are taken in another order). Returns the full
// planner's result for the caller's own checks.
#include <doctest/doctest.h>

#include <memory>

#include "same_result.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/full_planner.hpp"

namespace sextant::test {

enum class Refine : bool { no, yes };

template <class Model, class Profile, class Belief>
sparse::SparseResult<Profile::kMaxActions> check_adaptive_matches_full(const Model& model, const Belief& root,
                                                                       sparse::SparseParams p, Refine refine,
                                                                       int switch_per_iteration = 4) {
  auto full = std::make_unique<sparse::FullSparsePlanner<Model, Profile>>();
  const auto q = full->plan(model, root, p);
  REQUIRE(q.status == Status::ok);
  auto adaptive = std::make_unique<sparse::AdaptiveSparsePlanner<Model, Profile>>();
  p.initial_original_fraction = 1.0;
  const auto at_z = adaptive->plan(model, root, p);
  for (int a = 0; a < q.num_actions; ++a) {
    CAPTURE(a);
    CHECK(same(at_z.ub[a], q.q[a]));
    CHECK(same(at_z.lb[a], q.q[a]));
  }
  if (refine == Refine::yes) {
    p.initial_original_fraction = 0.0;
    p.stop_at_separation = false;
    p.max_iterations = Profile::kMaxIterations;
    p.switch_per_iteration = switch_per_iteration;
    const auto refined = adaptive->plan(model, root, p);
    for (int a = 0; a < q.num_actions; ++a) {
      CAPTURE(a);
      CHECK(refined.ub[a] == doctest::Approx(q.q[a]).epsilon(1e-9));
      CHECK(refined.lb[a] == doctest::Approx(q.q[a]).epsilon(1e-9));
    }
  }
  return q;
}

}  // namespace sextant::test
