#pragma once
// A pair of independent standard normals from one Philox block (a 2-D
// Gaussian step costs one block), drawn by the ziggurat method
// (base/ziggurat.hpp: exact, and bit-identical on every target).
#include <cstddef>
#include <cstdint>

#include "sextant/base/random.hpp"

namespace sextant::sparse {

struct NormalPair {
  double first = 0.0;
  double second = 0.0;
};

inline NormalPair normal_pair(const RandomStream& stream, std::uint32_t index) {
  const auto pair = stream.normal_pair(index);
  return {pair[0], pair[1]};
}

// out[i] = normal_pair(stream, i) for i < count, bit for bit, in batches: the
// Philox blocks of a batch are computed side by side (they vectorise), then
// every draw's ziggurat rectangle test, and only the ~1.2% of draws outside
// their rectangle take the scalar path. A node of the tree draws its N
// transition noises this way (the largest cost of a session after rewards).
void normal_pairs(const RandomStream& stream, std::size_t count, NormalPair* out);

// out[i] = stream.block(i) for i < count, computed side by side.
void philox_blocks(const RandomStream& stream, std::size_t count, philox::Block* out);

}  // namespace sextant::sparse
