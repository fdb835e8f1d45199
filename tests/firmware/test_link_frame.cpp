// The link's framing: CRC, encoding, and a decoder that survives garbage,
// truncated, corrupted, repeated and foreign-version frames.
#include <doctest/doctest.h>

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "alloc_guard.hpp"
#include "sextant/base/random.hpp"
#include "sextant/link/crc16.hpp"
#include "sextant/link/frame.hpp"

using namespace sextant;
using namespace sextant::link;

namespace {

// A byte sink with fixed capacity for building test streams.
struct Stream {
  std::array<std::uint8_t, 16384> bytes{};
  std::size_t size = 0;
  void put(std::uint8_t b) {
    REQUIRE(size < bytes.size());
    bytes[size++] = b;
  }
  void put(std::span<const std::uint8_t> s) {
    for (std::uint8_t b : s) put(b);
  }
  std::span<const std::uint8_t> view() const { return {bytes.data(), size}; }
};

std::size_t make_frame(std::uint8_t type, std::uint16_t seq, std::size_t payload_size, std::uint8_t fill,
                       std::span<std::uint8_t> out) {
  std::array<std::uint8_t, kMaxPayload> payload{};
  for (std::size_t i = 0; i < payload_size; ++i) payload[i] = static_cast<std::uint8_t>(fill + i);
  return encode_frame(type, seq, std::span<const std::uint8_t>(payload.data(), payload_size), out);
}

// Feeds `stream` to `decoder` in chunks of `chunk` bytes, collecting sequence numbers.
template <std::size_t N>
std::size_t decode_all(FrameDecoder& decoder, std::span<const std::uint8_t> stream, std::size_t chunk,
                       std::array<std::uint16_t, N>& sequences) {
  std::size_t found = 0;
  std::size_t pos = 0;
  Frame frame;
  while (pos < stream.size()) {
    const std::size_t n = std::min(chunk, stream.size() - pos);
    const std::size_t taken = decoder.write(stream.subspan(pos, n));
    pos += taken;
    while (decoder.next(frame)) {
      REQUIRE(found < N);
      sequences[found++] = frame.sequence;
    }
  }
  return found;
}

}  // namespace

TEST_CASE("CRC-16/CCITT-FALSE has its published check value") {
  constexpr std::string_view kCheck = "123456789";
  std::array<std::uint8_t, 9> data{};
  for (std::size_t i = 0; i < kCheck.size(); ++i) data[i] = static_cast<std::uint8_t>(kCheck[i]);
  CHECK(crc16(data) == 0x29B1);
  // Incremental use gives the same answer.
  const std::uint16_t half = crc16_update(kCrc16Initial, std::span<const std::uint8_t>(data.data(), 4));
  CHECK(crc16_update(half, std::span<const std::uint8_t>(data.data() + 4, 5)) == 0x29B1);
}

TEST_CASE("a frame round-trips for every payload length") {
  test::AllocationGuard guard;
  FrameDecoder decoder;
  for (std::size_t n = 0; n <= kMaxPayload; ++n) {
    std::array<std::uint8_t, kMaxFrameSize> buf{};
    const std::size_t size = make_frame(9, static_cast<std::uint16_t>(1000 + n), n, 3, buf);
    REQUIRE(size == kHeaderSize + n + kCrcSize);
    REQUIRE(decoder.write(std::span<const std::uint8_t>(buf.data(), size)) == size);
    Frame f;
    REQUIRE(decoder.next(f));
    CHECK(f.type == 9);
    CHECK(f.sequence == 1000 + n);
    CHECK(f.length == n);
    for (std::size_t i = 0; i < n; ++i) CHECK(f.payload[i] == static_cast<std::uint8_t>(3 + i));
    CHECK_FALSE(decoder.next(f));
  }
  CHECK(decoder.stats().frames == kMaxPayload + 1);
  CHECK(decoder.stats().crc_errors == 0);
  CHECK(guard.allocations() == 0);
}

TEST_CASE("encode refuses oversized payloads and short buffers") {
  std::array<std::uint8_t, kMaxPayload + 1> payload{};
  std::array<std::uint8_t, kMaxFrameSize + 8> out{};
  CHECK(encode_frame(1, 0, payload, out) == 0);
  std::array<std::uint8_t, 10> small{};
  CHECK(encode_frame(1, 0, std::span<const std::uint8_t>(payload.data(), 2), small) == 0);
  CHECK(encode_frame(1, 0, std::span<const std::uint8_t>(payload.data(), 1), small) == 10);
}

TEST_CASE("every single-bit flip of a frame is rejected") {
  std::array<std::uint8_t, kMaxFrameSize> good{};
  const std::size_t size = make_frame(4, 77, 20, 0x40, good);
  for (std::size_t byte = 0; byte < size; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::array<std::uint8_t, kMaxFrameSize> bad = good;
      bad[byte] = static_cast<std::uint8_t>(bad[byte] ^ (1u << bit));
      FrameDecoder decoder;
      decoder.write(std::span<const std::uint8_t>(bad.data(), size));
      // Pad with zeros so a corrupted length byte cannot leave the frame waiting.
      std::array<std::uint8_t, kMaxFrameSize> zeros{};
      decoder.write(zeros);
      Frame f;
      CHECK_FALSE(decoder.next(f));
    }
  }
}

TEST_CASE("garbage, a truncated frame and a length lie do not hide the next good frame") {
  Stream s;
  std::array<std::uint8_t, kMaxFrameSize> buf{};
  // Garbage with false sync bytes in it.
  const std::uint8_t garbage[] = {0x00, 0xA5, 0x13, 0xA5, 0xA5, 0x5A, 0x01, 0x02};
  s.put(garbage);
  // A frame cut short (its last 5 bytes lost), then a good frame.
  std::size_t n = make_frame(3, 1, 30, 0, buf);
  s.put(std::span<const std::uint8_t>(buf.data(), n - 5));
  n = make_frame(3, 2, 30, 0, buf);
  s.put(std::span<const std::uint8_t>(buf.data(), n));
  // A header whose length exceeds the maximum, then a good frame.
  const std::uint8_t liar[] = {kSync0, kSync1, kProtocolVersion, 3, 0, 0, 200};
  s.put(liar);
  n = make_frame(3, 3, 0, 0, buf);
  s.put(std::span<const std::uint8_t>(buf.data(), n));

  for (std::size_t chunk : {std::size_t{1}, std::size_t{3}, std::size_t{17}, std::size_t{4096}}) {
    CAPTURE(chunk);
    FrameDecoder decoder;
    std::array<std::uint16_t, 8> seqs{};
    const std::size_t found = decode_all(decoder, s.view(), chunk, seqs);
    REQUIRE(found == 2);
    CHECK(seqs[0] == 2);
    CHECK(seqs[1] == 3);
    CHECK(decoder.stats().crc_errors >= 1);
    CHECK(decoder.stats().length_errors >= 1);
  }
}

TEST_CASE("a frame of another protocol version is counted and not delivered") {
  std::array<std::uint8_t, kMaxFrameSize> buf{};
  std::array<std::uint8_t, 4> payload{1, 2, 3, 4};
  const std::size_t n = encode_frame(3, 5, payload, buf, kProtocolVersion + 1);
  FrameDecoder decoder;
  decoder.write(std::span<const std::uint8_t>(buf.data(), n));
  Frame f;
  CHECK_FALSE(decoder.next(f));
  CHECK(decoder.stats().version_errors == 1);
  CHECK(decoder.stats().crc_errors == 0);
  CHECK(decoder.buffered() == 0);
}

TEST_CASE("a full buffer refuses bytes until next() makes room") {
  FrameDecoder decoder;
  std::array<std::uint8_t, FrameDecoder::kBufferSize + 10> garbage{};
  garbage.fill(0x11);
  const std::size_t taken = decoder.write(garbage);
  CHECK(taken == FrameDecoder::kBufferSize);
  CHECK(decoder.stats().overflow_bytes == 10);
  Frame f;
  CHECK_FALSE(decoder.next(f));
  CHECK(decoder.buffered() == 0);  // all garbage discarded
  CHECK(decoder.stats().bytes_discarded == FrameDecoder::kBufferSize);
}

TEST_CASE("repeat filter drops a repeated frame and accepts the next one") {
  RepeatFilter filter;
  CHECK(filter.fresh(10));
  CHECK_FALSE(filter.fresh(10));
  CHECK(filter.fresh(11));
  CHECK_FALSE(filter.fresh(11));
  CHECK(filter.fresh(12));
  CHECK(filter.repeats() == 2);
  filter.reset();
  CHECK(filter.fresh(12));
}

TEST_CASE("a long noisy stream: every intact frame comes through, nothing else does") {
  // Frames with random payloads, separated by random garbage, some frames
  // truncated or corrupted, some repeated. The garbage is seeded, so the
  // stream is the same on every target.
  const RandomStream rng(2024, 1, Purpose::generic);
  Stream s;
  std::array<std::uint16_t, 512> expected{};
  std::size_t expected_count = 0;
  std::uint32_t draw = 0;
  // One draw per call, in program order (never two in one expression).
  const auto below = [&](std::uint32_t n) { return rng.below(draw++, n); };
  for (std::uint16_t seq = 0; seq < 150; ++seq) {
    const std::size_t garbage = below(12);
    for (std::size_t i = 0; i < garbage; ++i) s.put(static_cast<std::uint8_t>(below(256)));
    std::array<std::uint8_t, kMaxFrameSize> buf{};
    const std::size_t payload_size = below(kMaxPayload + 1);
    const auto fill = static_cast<std::uint8_t>(below(256));
    const std::size_t n = make_frame(6, seq, payload_size, fill, buf);
    const std::uint32_t fate = below(10);
    if (fate == 0) {  // truncated
      s.put(std::span<const std::uint8_t>(buf.data(), below(static_cast<std::uint32_t>(n))));
    } else if (fate == 1) {  // one byte corrupted
      const std::uint32_t at = below(static_cast<std::uint32_t>(n));
      buf[at] = static_cast<std::uint8_t>(buf[at] ^ (1 + below(255)));
      s.put(std::span<const std::uint8_t>(buf.data(), n));
    } else {
      const int copies = fate == 2 ? 2 : 1;  // repeated
      for (int c = 0; c < copies; ++c) {
        s.put(std::span<const std::uint8_t>(buf.data(), n));
        expected[expected_count++] = seq;
      }
    }
  }
  test::AllocationGuard guard;
  FrameDecoder decoder;
  RepeatFilter filter;
  std::array<std::uint16_t, 512> got{};
  const std::size_t found = decode_all(decoder, s.view(), 7, got);
  CHECK(guard.allocations() == 0);
  REQUIRE(found == expected_count);
  std::size_t fresh = 0;
  for (std::size_t i = 0; i < found; ++i) {
    CHECK(got[i] == expected[i]);
    if (filter.fresh(got[i])) ++fresh;
  }
  CHECK(filter.repeats() == found - fresh);
  CHECK(filter.repeats() > 0);
  CHECK(decoder.stats().crc_errors > 0);
}
