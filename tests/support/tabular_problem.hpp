#pragma once
// A seeded random POMDP (test_models.hpp's make_random), or Tiger
// (make_tiger), behind the tabular generative model of the particle-belief
// planners. Its alias tables live in the object (no heap, so the cross
// targets run it too).
#include <doctest/doctest.h>

#include <cstdint>

#include "sextant/pomdp/tabular_generative.hpp"
#include "test_models.hpp"

namespace sextant::test {

struct TigerTables {};  // TabularProblem<2, 3, 2>(TigerTables{}): the Tiger problem
inline constexpr TigerTables kTiger{};

template <int S, int A, int Z>
struct TabularProblem {
  static constexpr int kScratch = S > Z ? S : Z;

  TabularPomdpArrays<S, A, Z> storage;
  AliasEntry alias[A * S * S + A * S * Z];
  double log_obs[A * S * Z];
  std::uint32_t scratch_i[kScratch];
  double scratch_v[kScratch];
  TabularGenerative model;

  TabularProblem(std::uint64_t seed, double discount) {
    make_random(storage, S, A, Z, seed, discount);
    REQUIRE(model.build(storage.view(), alias, log_obs, scratch_i, scratch_v) == Status::ok);
  }
  explicit TabularProblem(TigerTables) {
    static_assert(S == 2 && A == 3 && Z == 2, "Tiger has 2 states, 3 actions and 2 observations");
    make_tiger(storage);
    REQUIRE(model.build(storage.view(), alias, log_obs, scratch_i, scratch_v) == Status::ok);
  }
  TabularProblem(const TabularProblem&) = delete;  // the model points into the tables
  TabularProblem& operator=(const TabularProblem&) = delete;
};

}  // namespace sextant::test
