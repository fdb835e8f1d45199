#include "sextant/link/frame.hpp"

#include <algorithm>

#include "sextant/link/crc16.hpp"

namespace sextant::link {

std::size_t encode_frame(std::uint8_t type, std::uint16_t sequence, std::span<const std::uint8_t> payload,
                         std::span<std::uint8_t> out, std::uint8_t version) {
  const std::size_t size = kHeaderSize + payload.size() + kCrcSize;
  if (payload.size() > kMaxPayload || out.size() < size) return 0;
  out[0] = kSync0;
  out[1] = kSync1;
  out[2] = version;
  out[3] = type;
  out[4] = static_cast<std::uint8_t>(sequence & 0xFFu);
  out[5] = static_cast<std::uint8_t>(sequence >> 8);
  out[6] = static_cast<std::uint8_t>(payload.size());
  std::copy(payload.begin(), payload.end(), out.begin() + kHeaderSize);
  const std::uint16_t crc = crc16(out.subspan(2, kHeaderSize - 2 + payload.size()));
  out[kHeaderSize + payload.size()] = static_cast<std::uint8_t>(crc & 0xFFu);
  out[kHeaderSize + payload.size() + 1] = static_cast<std::uint8_t>(crc >> 8);
  return size;
}

std::size_t FrameDecoder::write(std::span<const std::uint8_t> bytes) {
  const std::size_t room = kBufferSize - size_;
  const std::size_t taken = std::min(room, bytes.size());
  std::copy_n(bytes.begin(), taken, buffer_.begin() + static_cast<std::ptrdiff_t>(size_));
  size_ += taken;
  stats_.overflow_bytes += static_cast<std::uint32_t>(bytes.size() - taken);
  return taken;
}

void FrameDecoder::discard(std::size_t count) {
  std::copy(buffer_.begin() + static_cast<std::ptrdiff_t>(count), buffer_.begin() + static_cast<std::ptrdiff_t>(size_),
            buffer_.begin());
  size_ -= count;
}

void FrameDecoder::reset() { size_ = 0; }

bool FrameDecoder::next(Frame& out) {
  for (;;) {
    // Hunt for the two sync bytes; a lone 0xA5 at the end may be a start.
    std::size_t start = 0;
    while (start < size_ && !(buffer_[start] == kSync0 && (start + 1 == size_ || buffer_[start + 1] == kSync1))) {
      ++start;
    }
    if (start > 0) {
      stats_.bytes_discarded += static_cast<std::uint32_t>(start);
      discard(start);
    }
    if (size_ < kHeaderSize) return false;

    const std::size_t length = buffer_[6];
    if (length > kMaxPayload) {
      ++stats_.length_errors;
      ++stats_.bytes_discarded;
      discard(1);  // search again from the byte after this false start
      continue;
    }
    const std::size_t frame_size = kHeaderSize + length + kCrcSize;
    if (size_ < frame_size) return false;

    const std::uint16_t expected = crc16(std::span<const std::uint8_t>(buffer_.data() + 2, kHeaderSize - 2 + length));
    const auto received =
        static_cast<std::uint16_t>(buffer_[kHeaderSize + length] | (buffer_[kHeaderSize + length + 1] << 8));
    if (expected != received) {
      ++stats_.crc_errors;
      ++stats_.bytes_discarded;
      discard(1);
      continue;
    }
    if (buffer_[2] != kProtocolVersion) {
      ++stats_.version_errors;
      discard(frame_size);
      continue;
    }
    out.version = buffer_[2];
    out.type = buffer_[3];
    out.sequence = static_cast<std::uint16_t>(buffer_[4] | (buffer_[5] << 8));
    out.length = static_cast<std::uint8_t>(length);
    std::copy_n(buffer_.begin() + kHeaderSize, length, out.payload.begin());
    discard(frame_size);
    ++stats_.frames;
    return true;
  }
}

}  // namespace sextant::link
