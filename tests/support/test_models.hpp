#pragma once
// Small POMDPs for the core tests, written into the library's static storage
// (TabularPomdpArrays: no heap, so the same tests run on the cross targets):
// Tiger, the counterexample of docs/algorithm.md section 3, and seeded random
// problems.
#include <cmath>
#include <cstdint>

#include "sextant/base/random.hpp"
#include "sextant/pomdp/tabular_pomdp.hpp"

namespace sextant::test {

// The classic Tiger problem: states (tiger-left, tiger-right), actions
// (listen, open-left, open-right), listening is 85% accurate.
template <class Storage>
void make_tiger(Storage& m, double discount = 0.95) {
  m.resize(2, 3, 2);
  m.discount = discount;
  for (int s = 0; s < 2; ++s) {
    m.T(0, s, s) = 1.0;
    for (int a = 1; a < 3; ++a) m.T(a, s, 0) = m.T(a, s, 1) = 0.5;
    m.O(0, s, s) = 0.85;
    m.O(0, s, 1 - s) = 0.15;
    for (int a = 1; a < 3; ++a) m.O(a, s, 0) = m.O(a, s, 1) = 0.5;
  }
  m.R(0, 0) = m.R(1, 0) = -1.0;
  m.R(0, 1) = -100.0;  // open-left with the tiger behind it
  m.R(1, 1) = 10.0;
  m.R(0, 2) = 10.0;
  m.R(1, 2) = -100.0;
  m.initial_belief[0] = m.initial_belief[1] = 0.5;
}

// docs/algorithm.md section 3: states L0 R0 L1 R1 L2 R2 goal pit; every action
// moves L0->L1->L2 and R0->R1->R2; from L2 action 0 reaches the goal and
// action 1 the pit (R2 the reverse); goal and pit absorb with reward +10 / -10;
// one uninformative observation.
template <class Storage>
void make_paper_rule_counterexample(Storage& m) {
  enum { L0, R0, L1, R1, L2, R2, kGoal, kPit };
  m.resize(8, 2, 1);
  m.discount = 1.0;
  for (int a = 0; a < 2; ++a) {
    m.T(a, L0, L1) = m.T(a, L1, L2) = 1.0;
    m.T(a, R0, R1) = m.T(a, R1, R2) = 1.0;
    m.T(a, L2, a == 0 ? kGoal : kPit) = 1.0;
    m.T(a, R2, a == 0 ? kPit : kGoal) = 1.0;
    m.T(a, kGoal, kGoal) = m.T(a, kPit, kPit) = 1.0;
    for (int s = 0; s < 8; ++s) m.O(a, s, 0) = 1.0;
    m.R(kGoal, a) = 10.0;
    m.R(kPit, a) = -10.0;
  }
  m.initial_belief[L0] = m.initial_belief[R0] = 0.5;
}

// A random distribution on `n` points: normalised exponentials are uniform on
// the simplex. `sparsity` > 0 zeroes entries with that probability (one entry
// always survives), which exercises zero-probability branches.
inline void random_row(const RandomStream& stream, std::uint32_t first_index, double* row, int n, double sparsity) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto idx = first_index + static_cast<std::uint32_t>(2 * i);
    const bool zero = sparsity > 0.0 && i > 0 && stream.uniform(idx + 1) < sparsity;
    row[i] = zero ? 0.0 : -std::log(1.0 - stream.uniform(idx));
    sum += row[i];
  }
  for (int i = 0; i < n; ++i) row[i] /= sum;
}

// A seeded random POMDP with rewards uniform in [-1, 1].
template <class Storage>
void make_random(Storage& m, int S, int A, int Z, std::uint64_t seed, double discount, double sparsity = 0.0) {
  m.resize(S, A, Z);
  m.discount = discount;
  const RandomStream stream(seed, 0x7e57, Purpose::problem);
  std::uint32_t index = 0;
  for (int a = 0; a < A; ++a) {
    for (int s = 0; s < S; ++s) {
      random_row(stream, index, &m.T(a, s, 0), S, sparsity);
      index += static_cast<std::uint32_t>(2 * S);
      random_row(stream, index, &m.O(a, s, 0), Z, sparsity);
      index += static_cast<std::uint32_t>(2 * Z);
    }
  }
  for (int s = 0; s < S; ++s) {
    for (int a = 0; a < A; ++a) m.R(s, a) = 2.0 * stream.uniform(index++) - 1.0;
  }
  random_row(stream, index, m.initial_belief, S, 0.0);
}

}  // namespace sextant::test
