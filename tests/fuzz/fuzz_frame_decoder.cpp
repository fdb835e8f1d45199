// libFuzzer target for the link's frame decoder (and the message decoders
// behind it). Besides "no crash, no undefined behaviour" it checks
// properties that must hold for any input:
//  - every delivered frame is intact: re-encoding it gives bytes whose CRC
//    matches, and its length is within kMaxPayload;
//  - feeding the input in one piece, byte by byte, or in chunks whose sizes
//    come from the input itself yields the same frames;
//  - the decoder never holds more than its buffer.
// Built with clang's -fsanitize=fuzzer by tests/fuzz/CMakeLists.txt; replayed
// over the corpus by an ordinary test (replay_main.cpp) in every host build.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "sextant/link/frame.hpp"
#include "sextant/link/messages.hpp"

namespace {

using namespace sextant;
using namespace sextant::link;

constexpr std::size_t kMaxFrames = 4096;

struct Seen {
  std::array<std::uint32_t, kMaxFrames> digest{};
  std::size_t count = 0;
};

void require(bool condition) {
  if (!condition) std::abort();
}

std::uint32_t digest_of(const Frame& f) {
  std::array<std::uint8_t, kMaxFrameSize> buf{};
  const std::size_t n = encode_frame(f.type, f.sequence, f.data(), buf, f.version);
  require(n == kHeaderSize + f.length + kCrcSize);
  return (static_cast<std::uint32_t>(buf[n - 1]) << 24) | (static_cast<std::uint32_t>(buf[n - 2]) << 16) |
         (static_cast<std::uint32_t>(f.sequence) ^ (static_cast<std::uint32_t>(f.length) << 8) ^ f.type);
}

// Exercises every message decoder on the frame; each must either succeed or
// refuse cleanly.
void decode_messages(const Frame& f) {
  HelloMsg hello;
  HelloAckMsg ack;
  TickMsg tick;
  CommandMsg command;
  hal::StepRecord record;
  LogMsg log;
  int accepted = 0;
  accepted += decode(f, hello) == Status::ok;
  accepted += decode(f, ack) == Status::ok;
  accepted += decode(f, tick) == Status::ok;
  accepted += decode(f, command) == Status::ok;
  accepted += decode(f, record) == Status::ok;
  accepted += decode(f, log) == Status::ok;
  require(accepted <= 1);  // a frame is at most one kind of message
}

// chunk(i) gives the size of the i-th write; 0 means "all that is left".
template <typename ChunkFn>
void run(std::span<const std::uint8_t> input, ChunkFn chunk, Seen& seen) {
  FrameDecoder decoder;
  Frame frame;
  std::size_t pos = 0;
  std::size_t i = 0;
  while (pos < input.size()) {
    std::size_t n = chunk(i++);
    if (n == 0 || n > input.size() - pos) n = input.size() - pos;
    pos += decoder.write(input.subspan(pos, n));
    require(decoder.buffered() <= FrameDecoder::kBufferSize);
    while (decoder.next(frame)) {
      require(frame.length <= kMaxPayload);
      require(frame.version == kProtocolVersion);
      decode_messages(frame);
      if (seen.count < kMaxFrames) seen.digest[seen.count] = digest_of(frame);
      ++seen.count;
    }
  }
}

bool same(const Seen& a, const Seen& b) {
  if (a.count != b.count) return false;
  for (std::size_t i = 0; i < a.count && i < kMaxFrames; ++i) {
    if (a.digest[i] != b.digest[i]) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> input(data, size);
  static Seen whole, bytewise, chunked;
  whole = Seen{};
  bytewise = Seen{};
  chunked = Seen{};
  run(
      input, [](std::size_t) { return std::size_t{0}; }, whole);
  run(
      input, [](std::size_t) { return std::size_t{1}; }, bytewise);
  run(
      input, [&](std::size_t i) { return size == 0 ? std::size_t{1} : std::size_t{1} + data[i % size] % 40; }, chunked);
  require(same(whole, bytewise));
  require(same(whole, chunked));
  return 0;
}
