#include "cmsdk_uart.hpp"

namespace sextant::board {

void CmsdkUart::enable(std::uint32_t baud_divisor) {
  reg(kBaudDiv) = baud_divisor;
  reg(kCtrl) = kCtrlTxEnable | kCtrlRxEnable;
}

void CmsdkUart::write_byte(std::uint8_t byte) {
  while ((reg(kState) & kStateTxFull) != 0u) {
  }
  reg(kData) = byte;
}

void CmsdkUart::write(const std::uint8_t* data, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) write_byte(data[i]);
}

bool CmsdkUart::try_read_byte(std::uint8_t& byte) {
  if ((reg(kState) & kStateRxFull) == 0u) return false;
  byte = static_cast<std::uint8_t>(reg(kData) & 0xFFu);
  return true;
}

}  // namespace sextant::board
