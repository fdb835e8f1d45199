#pragma once
// Draws built on one Philox block: a pair of independent standard normals
// (Box-Muller keeping both the cosine and the sine branch, so a 2-D Gaussian
// step costs one block instead of two).
#include <cmath>
#include <cstdint>

#include "sextant/base/random.hpp"

namespace sextant::sparse {

struct NormalPair {
  double first = 0.0;
  double second = 0.0;
};

inline NormalPair normal_pair(const RandomStream& stream, std::uint32_t index) {
  const philox::Block b = stream.block(index);
  constexpr double kUnit = 1.0 / 9007199254740992.0;  // 2^-53
  const std::uint64_t bits1 = (static_cast<std::uint64_t>(b[1]) << 32) | b[0];
  const std::uint64_t bits2 = (static_cast<std::uint64_t>(b[3]) << 32) | b[2];
  const double u1 = 1.0 - static_cast<double>(bits1 >> 11) * kUnit;  // (0, 1]: log is finite
  const double u2 = static_cast<double>(bits2 >> 11) * kUnit;
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = kTwoPi * u2;
  return {radius * std::cos(angle), radius * std::sin(angle)};
}

}  // namespace sextant::sparse
