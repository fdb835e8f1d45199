#pragma once
// What the beacon sensor reports (the paper's Experiment 3): the robot's
// position relative to one beacon, z = x - x_b, plus noise, and which beacon.
// On the processor-in-the-loop link it travels as 20 little-endian bytes
// (beacon index, then the two coordinates as IEEE-754 bit patterns, so NaN
// and infinities arrive as sent and the gate decides about them).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace sextant::beacon {

struct BeaconReading {
  std::uint32_t beacon = 0;             // which beacon (index into the scenario's beacon table)
  std::array<double, 2> measurement{};  // position relative to the beacon, metres
};

inline constexpr std::size_t kReadingBytes = 20;

// The bytes written (0 when `out` is too small).
std::size_t encode_reading(const BeaconReading& r, std::span<std::uint8_t> out);
// false (and `out` untouched) unless `in` is exactly one encoded reading.
bool decode_reading(std::span<const std::uint8_t> in, BeaconReading& out);

}  // namespace sextant::beacon
