#pragma once
// A root particle set for the particle planners on a discrete POMDP: n
// equally weighted states drawn from its b0 by inverse CDF, from the stream
// (seed, 0xB0, filter), so the same seed gives the same root everywhere
// (`sextant plan --pomdp`, `sextant bench sparse`, the tests).
#include <cstddef>
#include <cstdint>

#include "sextant/base/random.hpp"
#include "sextant/pomdp/tabular_pomdp.hpp"
#include "sextant/sparse/particle_belief.hpp"

namespace sextant {

// The state of b0 that the uniform draw u in [0, 1) picks, by inverse CDF.
inline int b0_state(const TabularPomdp& pomdp, double u) {
  double c = 0.0;
  int s = 0;
  for (; s < pomdp.num_states - 1; ++s) {
    c += pomdp.initial_belief[static_cast<std::size_t>(s)];
    if (u < c) break;
  }
  return s;
}

template <std::size_t Capacity>
void sample_root_from_b0(const TabularPomdp& pomdp, int n, std::uint64_t seed,
                         sparse::ParticleBelief<int, Capacity>& root) {
  const RandomStream draw(seed, 0xB0ull, Purpose::filter);
  (void)root.assign_drawn(static_cast<std::size_t>(n),
                          [&](std::size_t i) { return b0_state(pomdp, draw.uniform(static_cast<std::uint32_t>(i))); });
}

}  // namespace sextant
