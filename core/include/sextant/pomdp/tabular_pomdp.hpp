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

#include "sextant/base/panic.hpp"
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

  double T(int a, int s, int s_next) const { return transition[index3(a, s, num_states, s_next, num_states)]; }
  double O(int a, int s_next, int z) const { return observation[index3(a, s_next, num_states, z, num_observations)]; }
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

// Static storage for a model of at most MaxS states, MaxA actions and MaxZ
// observations (firmware, tests), in the layout of TabularPomdp. The sizes
// start at the capacities; resize() sets smaller ones and zeroes the tables,
// which are then packed for the new sizes, so view() is a TabularPomdp of
// exactly num_states x num_actions x num_observations.
template <int MaxS, int MaxA, int MaxZ>
struct TabularPomdpArrays {
  int num_states = MaxS;
  int num_actions = MaxA;
  int num_observations = MaxZ;
  double discount = 1.0;
  double transition[MaxA * MaxS * MaxS] = {};
  double observation[MaxA * MaxS * MaxZ] = {};
  double reward[MaxS * MaxA] = {};
  double initial_belief[MaxS] = {};

  void resize(int s, int a, int z) {
    SEXTANT_CHECK(s >= 1 && s <= MaxS && a >= 1 && a <= MaxA && z >= 1 && z <= MaxZ);
    num_states = s;
    num_actions = a;
    num_observations = z;
    for (double& v : transition) v = 0.0;
    for (double& v : observation) v = 0.0;
    for (double& v : reward) v = 0.0;
    for (double& v : initial_belief) v = 0.0;
  }
  // The entries, indexed as TabularPomdp's T, O and R read them.
  double& T(int a, int s, int s_next) { return transition[(a * num_states + s) * num_states + s_next]; }
  double& O(int a, int s_next, int z) { return observation[(a * num_states + s_next) * num_observations + z]; }
  double& R(int s, int a) { return reward[s * num_actions + a]; }

  TabularPomdp view() const {
    const auto n = [](int k) { return static_cast<std::size_t>(k); };
    const int s = num_states, a = num_actions, z = num_observations;
    return TabularPomdp{s,
                        a,
                        z,
                        discount,
                        {transition, n(a * s * s)},
                        {observation, n(a * s * z)},
                        {reward, n(s * a)},
                        {initial_belief, n(s)}};
  }
};

}  // namespace sextant
