#pragma once
// The firmware's side of the processor-in-the-loop link, as a HAL board: the
// host's tick supplies the clock and the reading; the drive's command goes
// back as a command frame, telemetry as telemetry and log frames. The byte
// stream underneath is the board's (a UART, stdin/stdout).
#include <cstddef>
#include <cstdint>
#include <span>

#include "sextant/hal/hal.hpp"
#include "sextant/link/frame.hpp"
#include "sextant/link/messages.hpp"

namespace sextant::firmware {

class ByteStream {
 public:
  virtual ~ByteStream() = default;
  // Blocks until at least one byte is available; returns how many were read,
  // 0 at end of stream (the host went away).
  virtual std::size_t read(std::span<std::uint8_t> out) = 0;
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
};

// What the host asked for next.
enum class HostRequest : std::uint8_t { hello, tick, repeated_tick, shutdown, end_of_stream };

class LinkBoard final : public hal::BeaconSensor, public hal::Drive, public hal::Clock, public hal::Telemetry {
 public:
  explicit LinkBoard(ByteStream& stream) : stream_(&stream) {}

  // Reads until the next hello, fresh tick, repeated tick or shutdown.
  HostRequest wait();
  [[nodiscard]] const link::HelloMsg& hello() const { return hello_; }
  [[nodiscard]] const link::TickMsg& tick() const { return tick_; }

  void send_hello_ack(const link::HelloAckMsg& ack);
  // Sends the command of the current tick (after the cycle) and remembers it
  // for a repeated tick.
  void send_command();
  void resend_command();

  // hal::BeaconSensor: the tick's reading, once.
  bool poll(hal::BeaconReading& out) override;
  // hal::Drive
  Status apply(std::uint32_t action) override;
  void hold() override;
  // hal::Clock: the host's time, from the tick.
  std::uint64_t now_us() const override { return tick_.time_us; }
  // hal::Telemetry
  void record(const hal::TelemetryRecord& record) override;
  void log(hal::LogLevel level, const char* message) override;

  hal::Hal hal() { return hal::Hal{*this, *this, *this, *this}; }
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
  bool reading_pending_ = false;
  link::CommandMsg command_{};
  std::uint16_t next_sequence_ = 0;
};

}  // namespace sextant::firmware
