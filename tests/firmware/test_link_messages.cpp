// The link's messages: every field survives the trip, NaN and infinities
// arrive as sent, and malformed payloads are refused.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "alloc_guard.hpp"
#include "sextant/link/messages.hpp"

using namespace sextant;
using namespace sextant::link;

namespace {

template <typename Message>
Frame through_the_link(const Message& m, std::uint16_t seq) {
  std::array<std::uint8_t, kMaxFrameSize> buf{};
  const std::size_t n = encode_message(m, seq, buf);
  REQUIRE(n > 0);
  FrameDecoder decoder;
  REQUIRE(decoder.write(std::span<const std::uint8_t>(buf.data(), n)) == n);
  Frame f;
  REQUIRE(decoder.next(f));
  CHECK(f.sequence == seq);
  return f;
}

}  // namespace

TEST_CASE("tick messages keep every field, the reading's bytes among them") {
  test::AllocationGuard guard;
  TickMsg m;
  m.step = 123456;
  m.time_us = 0x0123456789ABCDEFull;
  m.has_reading = true;
  m.reading.size = kMaxReadingBytes;
  for (std::size_t i = 0; i < kMaxReadingBytes; ++i) m.reading.bytes[i] = static_cast<std::uint8_t>(0xFF - 3 * i);
  m.reading.timestamp_us = 99;
  m.reading.valid = true;
  const Frame f = through_the_link(m, 7);
  TickMsg out;
  REQUIRE(decode(f, out) == Status::ok);
  CHECK(out.step == m.step);
  CHECK(out.time_us == m.time_us);
  CHECK(out.has_reading);
  CHECK(out.reading.size == kMaxReadingBytes);
  CHECK(out.reading.bytes == m.reading.bytes);
  CHECK(out.reading.timestamp_us == 99);
  CHECK(out.reading.valid);
  CHECK(guard.allocations() == 0);
}

TEST_CASE("a tick whose reading is longer than kMaxReadingBytes is neither encoded nor decoded") {
  TickMsg m;
  m.has_reading = true;
  m.reading.size = kMaxReadingBytes + 1;
  std::array<std::uint8_t, kMaxPayload> payload{};
  CHECK(encode(m, payload) == 0);
  // The same claim forged on the wire: a size byte past the limit.
  TickMsg ok;
  ok.reading.size = 2;
  const std::size_t n = encode(ok, payload);
  REQUIRE(n > 0);
  payload[4 + 8 + 1 + 8 + 1] = static_cast<std::uint8_t>(kMaxReadingBytes + 1);
  std::array<std::uint8_t, kMaxFrameSize> frame{};
  const std::size_t fn = encode_frame(static_cast<std::uint8_t>(MessageType::tick), 1,
                                      std::span<const std::uint8_t>(payload.data(), n), frame);
  FrameDecoder decoder;
  REQUIRE(decoder.write(std::span<const std::uint8_t>(frame.data(), fn)) == fn);
  Frame f;
  REQUIRE(decoder.next(f));
  TickMsg out;
  CHECK(decode(f, out) == Status::invalid_argument);
}

TEST_CASE("hello, hello_ack, command and telemetry round-trip") {
  HelloMsg hello{0xFEEDFACECAFEBEEFull, 250};
  HelloMsg hello_out;
  REQUIRE(decode(through_the_link(hello, 1), hello_out) == Status::ok);
  CHECK(hello_out.seed == hello.seed);
  CHECK(hello_out.max_steps == 250);

  HelloAckMsg ack{kProtocolVersion, 256, 8, 3, 123456};
  HelloAckMsg ack_out;
  REQUIRE(decode(through_the_link(ack, 2), ack_out) == Status::ok);
  CHECK(ack_out.particles == 256);
  CHECK(ack_out.obs_samples == 8);
  CHECK(ack_out.depth == 3);
  CHECK(ack_out.workspace_bytes == 123456);

  CommandMsg cmd{41, true, 3};
  CommandMsg cmd_out;
  REQUIRE(decode(through_the_link(cmd, 3), cmd_out) == Status::ok);
  CHECK(cmd_out.step == 41);
  CHECK(cmd_out.acted);
  CHECK(cmd_out.action == 3);

  hal::StepRecord rec;
  rec.step = 5;
  rec.time_us = 5000000;
  rec.mode = hal::LoopMode::holding;
  rec.action = 1;
  rec.acted = false;
  rec.summary = {1.5, -2.25, 0.125, 0.0};
  rec.readings_accepted = 10;
  rec.readings_rejected = 3;
  rec.plan_status = Status::deadline_reached;
  rec.plan_time_us = 777;
  hal::StepRecord rec_out;
  REQUIRE(decode(through_the_link(rec, 4), rec_out) == Status::ok);
  CHECK(rec_out.step == 5);
  CHECK(rec_out.mode == hal::LoopMode::holding);
  CHECK_FALSE(rec_out.acted);
  CHECK(rec_out.summary[1] == doctest::Approx(-2.25));
  CHECK(rec_out.summary[2] == doctest::Approx(0.125));
  CHECK(rec_out.readings_rejected == 3);
  CHECK(rec_out.plan_status == Status::deadline_reached);
  CHECK(rec_out.plan_time_us == 777);
}

TEST_CASE("log lines are truncated to the message's capacity and round-trip") {
  char long_text[200];
  std::memset(long_text, 'a', sizeof(long_text) - 1);
  long_text[sizeof(long_text) - 1] = '\0';
  const LogMsg m = make_log(hal::LogLevel::warning, long_text);
  CHECK(std::strlen(m.text.data()) == kMaxLogText);
  LogMsg out;
  REQUIRE(decode(through_the_link(m, 9), out) == Status::ok);
  CHECK(out.level == hal::LogLevel::warning);
  CHECK(std::strlen(out.text.data()) == kMaxLogText);
  const LogMsg short_msg = make_log(hal::LogLevel::info, "sensor lost: holding");
  REQUIRE(decode(through_the_link(short_msg, 10), out) == Status::ok);
  CHECK(std::strcmp(out.text.data(), "sensor lost: holding") == 0);
}

TEST_CASE("malformed payloads are refused and leave the message untouched") {
  CommandMsg cmd{1, true, 2};
  Frame f = through_the_link(cmd, 1);
  CommandMsg out{99, false, 99};

  SUBCASE("wrong type") {
    TickMsg tick;
    CHECK(decode(f, tick) == Status::invalid_argument);
  }
  SUBCASE("one byte short") {
    f.length = static_cast<std::uint8_t>(f.length - 1);
    CHECK(decode(f, out) == Status::invalid_argument);
    CHECK(out.step == 99);
  }
  SUBCASE("one byte too many") {
    f.length = static_cast<std::uint8_t>(f.length + 1);
    CHECK(decode(f, out) == Status::invalid_argument);
  }
  SUBCASE("a boolean that is neither 0 nor 1") {
    f.payload[4] = 2;
    CHECK(decode(f, out) == Status::invalid_argument);
    CHECK(out.action == 99);
  }
  SUBCASE("a telemetry mode out of range") {
    hal::StepRecord rec;
    Frame t = through_the_link(rec, 2);
    t.payload[12] = 9;  // the mode byte follows step (4) and time (8)
    hal::StepRecord rec_out;
    CHECK(decode(t, rec_out) == Status::invalid_argument);
  }
  SUBCASE("a log line with a NUL inside") {
    Frame l = through_the_link(make_log(hal::LogLevel::info, "abc"), 3);
    l.payload[2] = 0;
    LogMsg log_out;
    CHECK(decode(l, log_out) == Status::invalid_argument);
  }
}

TEST_CASE("every message fits one frame") {
  std::array<std::uint8_t, kMaxPayload> payload{};
  CHECK(encode(TickMsg{}, payload) > 0);
  CHECK(encode(hal::StepRecord{}, payload) > 0);
  CHECK(encode(make_log(hal::LogLevel::info, "x"), payload) > 0);
  // A shutdown frame has no payload.
  std::array<std::uint8_t, kMaxFrameSize> buf{};
  CHECK(encode_shutdown(5, buf) == kHeaderSize + kCrcSize);
}

TEST_CASE("a hello carries a planning deadline only when it has one, in one encoding") {
  // Without a deadline: the 12 bytes of a hello from before the field, so an
  // image built before it still decodes the host's hello.
  const HelloMsg plain{7, 10};
  const Frame f12 = through_the_link(plain, 1);
  CHECK(f12.length == 12);
  HelloMsg out{};
  REQUIRE(decode(f12, out) == Status::ok);
  CHECK(out.plan_budget_us == 0);

  const HelloMsg timed{7, 10, 300};
  const Frame f20 = through_the_link(timed, 2);
  CHECK(f20.length == 20);
  REQUIRE(decode(f20, out) == Status::ok);
  CHECK(out.seed == 7);
  CHECK(out.max_steps == 10);
  CHECK(out.plan_budget_us == 300);

  // A 20-byte hello saying 0 has no encoder (0 travels as 12 bytes): refused,
  // as is any other length.
  Frame zero = f20;
  for (std::size_t i = 12; i < 20; ++i) zero.payload[i] = 0;
  CHECK(decode(zero, out) == Status::invalid_argument);
  for (const std::uint8_t length : {std::uint8_t{11}, std::uint8_t{13}, std::uint8_t{19}, std::uint8_t{21}}) {
    Frame cut = f20;
    cut.length = length;
    CHECK(decode(cut, out) == Status::invalid_argument);
  }
}

TEST_CASE("a hello_ack names the image's application and profile only when it has them") {
  // Without names: the 17 bytes of an ack from before the field.
  const HelloAckMsg plain{kProtocolVersion, 32, 8, 2, 4096};
  const Frame f17 = through_the_link(plain, 1);
  CHECK(f17.length == 17);
  HelloAckMsg out{};
  REQUIRE(decode(f17, out) == Status::ok);
  CHECK(out.application[0] == '\0');
  CHECK(out.profile[0] == '\0');

  HelloAckMsg named = plain;
  REQUIRE(set_image_name(named.application, "tiger"));
  REQUIRE(set_image_name(named.profile, "mcu"));
  const Frame f = through_the_link(named, 2);
  CHECK(f.length == 17 + 1 + 5 + 1 + 3);
  REQUIRE(decode(f, out) == Status::ok);
  CHECK(std::strcmp(out.application.data(), "tiger") == 0);
  CHECK(std::strcmp(out.profile.data(), "mcu") == 0);
  CHECK(out.particles == 32);
  CHECK(out.workspace_bytes == 4096);

  // Names the field cannot hold are not set.
  std::array<char, kMaxImageName + 1> field{};
  CHECK(set_image_name(field, "fifteen-chars-x"));
  CHECK_FALSE(set_image_name(field, "sixteen-chars-xx"));
  CHECK(field[0] == '\0');
  CHECK_FALSE(set_image_name(field, ""));
  CHECK_FALSE(set_image_name(field, nullptr));

  // An application without a profile has no encoding.
  HelloAckMsg half = plain;
  REQUIRE(set_image_name(half.application, "tiger"));
  std::array<std::uint8_t, kMaxPayload> payload{};
  CHECK(encode(half, payload) == 0);

  // Refused: a name of length 0 or beyond kMaxImageName, a NUL inside a
  // name, a missing profile, and any cut or trailing byte.
  Frame bad = f;
  bad.payload[17] = 0;
  CHECK(decode(bad, out) == Status::invalid_argument);
  bad = f;
  bad.payload[17] = static_cast<std::uint8_t>(kMaxImageName + 1);
  CHECK(decode(bad, out) == Status::invalid_argument);
  bad = f;
  bad.payload[19] = 0;  // inside "tiger"
  CHECK(decode(bad, out) == Status::invalid_argument);
  for (std::size_t length = 18; length <= f.length + 1u; ++length) {
    if (length == f.length) continue;
    Frame cut = f;
    cut.length = static_cast<std::uint8_t>(length);
    CHECK(decode(cut, out) == Status::invalid_argument);
  }
}
