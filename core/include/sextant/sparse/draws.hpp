#pragma once
// A pair of independent standard normals from one Philox block (a 2-D
// Gaussian step costs one block), drawn by the ziggurat method
// (base/ziggurat.hpp: exact, and bit-identical on every target).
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

}  // namespace sextant::sparse
