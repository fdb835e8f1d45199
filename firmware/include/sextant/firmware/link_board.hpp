#pragma once
// The firmware's side of the processor-in-the-loop link, as a HAL board: the
// host's tick supplies the clock and the reading (as the application's bytes;
// LinkSensor decodes them); the actuator's command goes back as a command
// frame, telemetry as telemetry and log frames. The byte stream underneath is
// the board's (a UART, stdin/stdout).
#include <cstddef>
#include <cstdint>
#include <span>

#include "sextant/hal/hal.hpp"
#include "sextant/link/frame.hpp"
#include "sextant/link/messages.hpp"
#include "sextant/link/mission_upload.hpp"

namespace sextant::firmware {

using hal::ByteStream;

// What the host asked for next.
enum class HostRequest : std::uint8_t { hello, tick, repeated_tick, mission_chunk, shutdown, end_of_stream };

class LinkBoard final : public hal::Actuator, public hal::Clock, public hal::Telemetry {
 public:
  explicit LinkBoard(ByteStream& stream) : stream_(&stream) {}

  // Reads until the next hello, fresh tick, repeated tick, fresh mission
  // chunk or shutdown.
  HostRequest wait();
  [[nodiscard]] const link::HelloMsg& hello() const { return hello_; }
  [[nodiscard]] const link::TickMsg& tick() const { return tick_; }
  [[nodiscard]] const link::MissionChunkMsg& mission_chunk() const { return chunk_; }

  void send_hello_ack(const link::HelloAckMsg& ack);
  void send_mission_ack(const link::MissionAckMsg& ack);
  // Sends the command of the current tick (after the cycle) and remembers it
  // for a repeated tick.
  void send_command();
  void resend_command();

  // The tick's reading as bytes, once.
  bool poll_bytes(link::ReadingBytes& out);
  // hal::Actuator
  Status apply(std::uint32_t action) override;
  void hold() override;
  // hal::Clock: the host's time, from the tick.
  std::uint64_t now_us() const override { return tick_.time_us; }
  // hal::Telemetry
  void record(const hal::StepRecord& record) override;
  void log(hal::LogLevel level, const char* message) override;

  [[nodiscard]] const link::DecoderStats& decoder_stats() const { return decoder_.stats(); }

 private:
  template <typename Message>
  void send(const Message& m) {
    std::array<std::uint8_t, link::kMaxFrameSize> frame{};
    const std::size_t n = link::encode_message(m, next_sequence_++, frame);
    if (n > 0) stream_->write(std::span<const std::uint8_t>(frame.data(), n));
  }

  ByteStream* stream_;
  link::FrameDecoder decoder_;
  link::RepeatFilter repeats_;
  link::HelloMsg hello_{};
  link::TickMsg tick_{};
  link::MissionChunkMsg chunk_{};
  bool reading_pending_ = false;
  link::CommandMsg command_{};
  std::uint16_t next_sequence_ = 0;
};

// A tick's reading bytes as the sensor's reading, decoded by `Codec`
// (Codec::decode_reading(bytes, value) -> bool). Bytes that do not decode
// arrive as a reading flagged invalid, so the loop's gate counts them.
template <typename Value, typename Codec>
hal::Reading<Value> reading_from_link(const link::ReadingBytes& raw) {
  hal::Reading<Value> r;
  r.timestamp_us = raw.timestamp_us;
  r.valid = Codec::decode_reading(std::span<const std::uint8_t>(raw.bytes.data(), raw.size), r.value) && raw.valid;
  return r;
}

// The link's sensor for readings of type `Value`, decoded by `Codec`
// (Codec::decode_reading(bytes, value) -> bool). Bytes that do not decode
// arrive as a reading flagged invalid, so the loop's gate counts them.
template <typename Value, typename Codec>
class LinkSensor final : public hal::Sensor<Value> {
 public:
  explicit LinkSensor(LinkBoard& board) : board_(&board) {}
  bool poll(hal::Reading<Value>& out) override {
    link::ReadingBytes raw;
    if (!board_->poll_bytes(raw)) return false;
    out = reading_from_link<Value, Codec>(raw);
    return true;
  }

 private:
  LinkBoard* board_;
};

}  // namespace sextant::firmware
