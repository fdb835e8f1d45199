#pragma once
// A discrete POMDP as flat tables (docs/algorithm.md section 1).
//
// Storage is the caller's: TabularPomdp is a view of spans. Why not a
// compile-time-sized model? The problems differ by orders of magnitude
// (Tiger: 2 states; the paper's Experiment 2: 1000 states, 2000 observations,
// 32 MB of observation table), so one capacity would waste memory on the MCU or
// be too small on the host. Core never allocates: the firmware points the view
// at static arrays (see TabularPomdpArrays), and the host tool allocates the
// tables once, before planning, when it reads the file.
#include <cstddef>
#include <span>

#include "sextant/base/status.hpp"

namespace sextant {

struct TabularPomdp {
  int num_states = 0;
  int num_actions = 0;
  int num_observations = 0;
  double discount = 1.0;
  std::span<const double> transition;      // T(s'|s,a) at [(a * S + s) * S + s']
  std::span<const double> observation;     // O(z|s',a) at [(a * S + s') * Z + z]
  std::span<const double> reward;          // R(s,a) at [s * A + a]
  std::span<const double> initial_belief;  // b0(s) at [s]

  double T(int a, int s, int s_next) const {
    return transition[index3(a, s, num_states, s_next, num_states)];
  }
  double O(int a, int s_next, int z) const {
    return observation[index3(a, s_next, num_states, z, num_observations)];
  }
  double R(int s, int a) const { return reward[static_cast<std::size_t>(s) * num_actions + a]; }

  std::span<const double> transition_row(int a, int s) const {
    return transition.subspan(index3(a, s, num_states, 0, num_states), static_cast<std::size_t>(num_states));
  }
  std::span<const double> observation_row(int a, int s_next) const {
    return observation.subspan(index3(a, s_next, num_states, 0, num_observations),
                               static_cast<std::size_t>(num_observations));
  }

  // The largest |R(s,a)|: bounds |V| by V_max = R_max * (number of decisions).
  double max_abs_reward() const;

 private:
  static std::size_t index3(int a, int s, int rows, int col, int cols) {
    return (static_cast<std::size_t>(a) * rows + s) * cols + col;
  }
};

// Checks sizes, that every probability row sums to 1 within `tolerance` and
// has no negative entry, that the initial belief is a distribution and that the
// discount lies in (0, 1]. Returns invalid_argument on the first violation.
Status validate(const TabularPomdp& model, double tolerance = 1e-6);

// Static storage for a model known at compile time (firmware, tests).
template <int S, int A, int Z>
struct TabularPomdpArrays {
  double transition[A * S * S] = {};
  double observation[A * S * Z] = {};
  double reward[S * A] = {};
  double initial_belief[S] = {};
  double discount = 1.0;

  TabularPomdp view() const {
    return TabularPomdp{S, A, Z, discount, transition, observation, reward, initial_belief};
  }
};

}  // namespace sextant
