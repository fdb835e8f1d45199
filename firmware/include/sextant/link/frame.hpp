#pragma once
// The link's framing: messages over a byte stream (a UART, a pipe) that may
// lose, corrupt, cut short or repeat bytes and frames.
//
//   offset  size  field
//   0       2     sync: 0xA5 0x5A
//   2       1     protocol version (kProtocolVersion)
//   3       1     message type
//   4       2     sequence number, little-endian (the sender counts up)
//   6       1     payload length, 0..kMaxPayload
//   7       n     payload
//   7+n     2     CRC-16/CCITT-FALSE of bytes 2 .. 7+n-1, little-endian
//
// The header layout is the same in every protocol version, so a receiver can
// check a frame of another version and say "wrong version" instead of
// "garbage". Fixed buffers, no heap, no exceptions.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace sextant::link {

inline constexpr std::uint8_t kSync0 = 0xA5;
inline constexpr std::uint8_t kSync1 = 0x5A;
inline constexpr std::uint8_t kProtocolVersion = 2;  // 2: readings as application bytes
inline constexpr std::size_t kHeaderSize = 7;
inline constexpr std::size_t kCrcSize = 2;
inline constexpr std::size_t kMaxPayload = 96;
inline constexpr std::size_t kMaxFrameSize = kHeaderSize + kMaxPayload + kCrcSize;

struct Frame {
  std::uint8_t version = kProtocolVersion;
  std::uint8_t type = 0;
  std::uint16_t sequence = 0;
  std::uint8_t length = 0;
  std::array<std::uint8_t, kMaxPayload> payload{};

  [[nodiscard]] std::span<const std::uint8_t> data() const { return {payload.data(), length}; }
};

// Writes one frame into `out`. Returns the frame's size, or 0 (nothing
// written) when the payload is longer than kMaxPayload or `out` is too small.
std::size_t encode_frame(std::uint8_t type, std::uint16_t sequence, std::span<const std::uint8_t> payload,
                         std::span<std::uint8_t> out, std::uint8_t version = kProtocolVersion);

// What the decoder has thrown away, and why.
struct DecoderStats {
  std::uint32_t frames = 0;           // frames delivered
  std::uint32_t bytes_discarded = 0;  // bytes skipped while hunting for a frame start
  std::uint32_t length_errors = 0;    // header announced more than kMaxPayload
  std::uint32_t crc_errors = 0;       // complete candidate whose CRC did not match
  std::uint32_t version_errors = 0;   // intact frame of another protocol version (not delivered)
  std::uint32_t overflow_bytes = 0;   // bytes refused by write() because the buffer was full
};

// Streaming decoder. Bytes go in with write(), frames come out of next().
// After a bad candidate (length or CRC), the decoder drops only its first sync
// byte and searches the bytes it already holds again, so a good frame that
// starts inside a corrupted or truncated one is still found.
class FrameDecoder {
 public:
  // Two frames' worth: a full candidate plus the start of the next one.
  static constexpr std::size_t kBufferSize = 2 * kMaxFrameSize;

  // Takes as many bytes as there is room for and returns how many it took.
  // Call next() until it returns false to make room again.
  std::size_t write(std::span<const std::uint8_t> bytes);
  // The next intact frame of this protocol version, if one is complete.
  [[nodiscard]] bool next(Frame& out);
  // Forgets any partial frame (e.g. after the peer restarted).
  void reset();

  [[nodiscard]] const DecoderStats& stats() const { return stats_; }
  [[nodiscard]] std::size_t buffered() const { return size_; }

 private:
  void discard(std::size_t count);

  std::array<std::uint8_t, kBufferSize> buffer_{};
  std::size_t size_ = 0;
  DecoderStats stats_{};
};

// Drops repeated frames: a frame whose sequence number equals the last one
// accepted is a repeat (the sender counts up by one per new frame).
class RepeatFilter {
 public:
  // True for a new frame (and remembers it), false for a repeat.
  [[nodiscard]] bool fresh(std::uint16_t sequence) {
    if (has_last_ && sequence == last_) {
      ++repeats_;
      return false;
    }
    has_last_ = true;
    last_ = sequence;
    return true;
  }
  void reset() { has_last_ = false; }
  [[nodiscard]] std::uint32_t repeats() const { return repeats_; }

 private:
  bool has_last_ = false;
  std::uint16_t last_ = 0;
  std::uint32_t repeats_ = 0;
};

}  // namespace sextant::link
