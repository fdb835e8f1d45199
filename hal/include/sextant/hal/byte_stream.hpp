#pragma once
// A byte stream: the board's link to the outside (a UART, a USB CDC port,
// stdin/stdout of a Linux process). Framing and messages sit above it.
#include <cstddef>
#include <cstdint>
#include <span>

namespace sextant::hal {

class ByteStream {
 public:
  virtual ~ByteStream() = default;
  // Blocks until at least one byte is available; returns how many were read,
  // 0 at end of stream (the other side went away).
  virtual std::size_t read(std::span<std::uint8_t> out) = 0;
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
};

}  // namespace sextant::hal
