#pragma once
// The particle planners' parameters the tests vary: depth d, C observation
// samples, N particles, the seed and the leaf expectation; the rest at their
// defaults (sparse_types.hpp).
#include <cstdint>

#include "sextant/sparse/sparse_types.hpp"

namespace sextant::test {

inline sparse::SparseParams sparse_params(int depth, int c, int n, std::uint64_t seed, bool leaf_expectation = false) {
  sparse::SparseParams p;
  p.depth = depth;
  p.obs_samples = c;
  p.particles = n;
  p.seed = seed;
  p.leaf_expectation = leaf_expectation;
  return p;
}

}  // namespace sextant::test
