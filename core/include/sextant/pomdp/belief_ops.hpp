#pragma once
// Exact belief arithmetic on a tabular POMDP: prediction, the observation
// update and the expected reward. Beliefs are spans of num_states doubles
// owned by the caller.
#include <span>

#include "sextant/pomdp/tabular_pomdp.hpp"

namespace sextant::exact {

// How a decision node combines its actions' values: the Bellman max, or the
// min that the certified lower bound takes below a simplified node.
enum class Op : unsigned char { max, min };

inline double combine(Op op, double a, double b) {
  if (op == Op::max) return a > b ? a : b;
  return a < b ? a : b;
}

// predicted(x') = sum_x belief(x) T(x'|x,a).
void predict(const TabularPomdp& m, int a, std::span<const double> belief, std::span<double> predicted);

// r(b,a) = sum_x b(x) R(x,a).
double expected_reward(const TabularPomdp& m, std::span<const double> belief, int a);

// unnormalised(x') = predicted(x') O(z|x',a); returns P(z | b, a), their sum.
double observation_joint(const TabularPomdp& m, int a, int z, std::span<const double> predicted,
                         std::span<double> unnormalised);

// op over actions of r(b,a): the value of a belief at the last decision.
double last_decision_value(const TabularPomdp& m, std::span<const double> belief, Op op);

}  // namespace sextant::exact
