#pragma once
// Polled driver of the ARM CMSDK APB UART (the MPS2's UARTs; UART0 at
// 0x40004000 is qemu's first -serial). No interrupts, no buffers of its own:
// the link layer above keeps the fixed-size buffers.
#include <cstddef>
#include <cstdint>

namespace sextant::board {

class CmsdkUart {
 public:
  static constexpr std::uintptr_t kUart0 = 0x40004000u;

  explicit CmsdkUart(std::uintptr_t base = kUart0) : base_(base) {}

  // Enables transmit and receive. qemu ignores the baud divisor but wants it
  // >= 16 to be a valid setting, as real hardware does.
  void enable(std::uint32_t baud_divisor = 16);

  // Blocks until the byte is accepted by the transmitter.
  void write_byte(std::uint8_t byte);
  void write(const std::uint8_t* data, std::size_t size);

  // True and the byte when one has arrived; false at once otherwise.
  bool try_read_byte(std::uint8_t& byte);

 private:
  static constexpr std::uintptr_t kData = 0x00, kState = 0x04, kCtrl = 0x08, kBaudDiv = 0x10;
  static constexpr std::uint32_t kStateTxFull = 1u << 0, kStateRxFull = 1u << 1;
  static constexpr std::uint32_t kCtrlTxEnable = 1u << 0, kCtrlRxEnable = 1u << 1;

  volatile std::uint32_t& reg(std::uintptr_t offset) const {
    return *reinterpret_cast<volatile std::uint32_t*>(base_ + offset);
  }

  std::uintptr_t base_;
};

}  // namespace sextant::board
