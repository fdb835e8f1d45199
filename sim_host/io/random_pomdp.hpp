#pragma once
// Seeded random discrete POMDPs, for property tests, benchmarks and
// `sextant random-pomdp`. Every T(.|s,a) and O(.|s',a) row is uniform on the
// probability simplex (normalised i.i.d. exponentials = Dirichlet(1,...,1)),
// R(s,a) is uniform in [reward_min, reward_max], the start is uniform.
// The numbers come from RandomStream(seed, ., Purpose::problem), so the same
// arguments give the same tables on every machine.
#include <cstdint>

#include "io/pomdp_file.hpp"

namespace sextant::io {

inline constexpr double kMaxRandomReward = 1e12;

struct RandomPomdpSpec {
  int states = 0;
  int actions = 0;
  int observations = 0;
  std::uint64_t seed = 0;
  double discount = 0.95;
  double reward_min = 0.0;
  double reward_max = 1.0;
};

// Throws std::invalid_argument when a dimension is outside [1, kMax*], the
// tables would exceed kMaxTableEntries, the discount is outside (0, 1] or the
// reward range is not min <= max within [-kMaxRandomReward, kMaxRandomReward].
PomdpTables make_random_pomdp(const RandomPomdpSpec& spec);

inline PomdpTables make_random_pomdp(int states, int actions, int observations, std::uint64_t seed,
                                     double discount = 0.95, double reward_min = 0.0, double reward_max = 1.0) {
  return make_random_pomdp(RandomPomdpSpec{states, actions, observations, seed, discount, reward_min, reward_max});
}

}  // namespace sextant::io
