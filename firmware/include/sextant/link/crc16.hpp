#pragma once
// CRC-16/CCITT-FALSE (polynomial 0x1021, initial value 0xFFFF, no reflection,
// no final xor; check value of "123456789" is 0x29B1): the link's frame check.
#include <cstddef>
#include <cstdint>
#include <span>

namespace sextant::link {

inline constexpr std::uint16_t kCrc16Initial = 0xFFFFu;

// Continues a CRC over `data` (start from kCrc16Initial).
std::uint16_t crc16_update(std::uint16_t crc, std::span<const std::uint8_t> data);

inline std::uint16_t crc16(std::span<const std::uint8_t> data) { return crc16_update(kCrc16Initial, data); }

}  // namespace sextant::link
