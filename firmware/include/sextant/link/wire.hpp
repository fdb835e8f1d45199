#pragma once
// Little-endian field encoding of message payloads. Doubles travel as their
// IEEE-754 bit patterns, so NaN and infinities arrive exactly as sent (the
// firmware's reading gate, not the link, decides what to do with them) and
// every target decodes the same numbers. Both classes are bounds-checked: a
// read or write past the end sets ok() to false and leaves the data alone.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>

namespace sextant::link {

class ByteWriter {
 public:
  explicit ByteWriter(std::span<std::uint8_t> out) : out_(out) {}

  void u8(std::uint8_t v) { put(v, 1); }
  void u16(std::uint16_t v) { put(v, 2); }
  void u32(std::uint32_t v) { put(v, 4); }
  void u64(std::uint64_t v) { put(v, 8); }
  void f64(double v) { put(std::bit_cast<std::uint64_t>(v), 8); }
  void boolean(bool v) { u8(v ? 1 : 0); }

  [[nodiscard]] bool ok() const { return ok_; }
  [[nodiscard]] std::size_t size() const { return used_; }

 private:
  void put(std::uint64_t v, std::size_t bytes) {
    if (!ok_ || out_.size() - used_ < bytes) {
      ok_ = false;
      return;
    }
    for (std::size_t i = 0; i < bytes; ++i) out_[used_ + i] = static_cast<std::uint8_t>(v >> (8 * i));
    used_ += bytes;
  }

  std::span<std::uint8_t> out_;
  std::size_t used_ = 0;
  bool ok_ = true;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> in) : in_(in) {}

  std::uint8_t u8() { return static_cast<std::uint8_t>(get(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(get(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(get(4)); }
  std::uint64_t u64() { return get(8); }
  double f64() { return std::bit_cast<double>(get(8)); }
  // Only 0 and 1 are booleans; anything else makes the payload invalid.
  bool boolean() {
    const std::uint8_t v = u8();
    if (v > 1) ok_ = false;
    return v == 1;
  }

  [[nodiscard]] bool ok() const { return ok_; }
  // True when every byte was read and nothing went wrong: payloads have an
  // exact size, so trailing bytes are an error too.
  [[nodiscard]] bool finished() const { return ok_ && used_ == in_.size(); }
  void fail() { ok_ = false; }

 private:
  std::uint64_t get(std::size_t bytes) {
    if (!ok_ || in_.size() - used_ < bytes) {
      ok_ = false;
      return 0;
    }
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(in_[used_ + i]) << (8 * i);
    used_ += bytes;
    return v;
  }

  std::span<const std::uint8_t> in_;
  std::size_t used_ = 0;
  bool ok_ = true;
};

}  // namespace sextant::link
