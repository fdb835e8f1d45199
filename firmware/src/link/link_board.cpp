#include "sextant/firmware/link_board.hpp"

namespace sextant::firmware {

HostRequest LinkBoard::wait() {
  static_assert(link::FrameDecoder::kBufferSize - link::kMaxFrameSize >= 64);
  std::array<std::uint8_t, 64> chunk{};
  link::Frame frame;
  for (;;) {
    while (decoder_.next(frame)) {
      const bool fresh = repeats_.fresh(frame.sequence);
      switch (static_cast<link::MessageType>(frame.type)) {
        case link::MessageType::hello:
          if (link::decode(frame, hello_) == Status::ok) {
            repeats_.reset();
            (void)repeats_.fresh(frame.sequence);
            return HostRequest::hello;
          }
          break;
        case link::MessageType::tick: {
          link::TickMsg t;
          if (link::decode(frame, t) != Status::ok) break;
          if (!fresh) return HostRequest::repeated_tick;
          tick_ = t;
          reading_pending_ = t.has_reading;
          command_ = link::CommandMsg{t.step, false, 0};
          return HostRequest::tick;
        }
        case link::MessageType::mission_chunk:
          // A repeated chunk was staged already: taking it twice would look
          // like a chunk out of order.
          if (fresh && link::decode(frame, chunk_) == Status::ok) return HostRequest::mission_chunk;
          break;
        case link::MessageType::shutdown:
          if (frame.length == 0) return HostRequest::shutdown;
          break;
        default: break;  // not for the firmware: ignore
      }
    }
    // next() has drained every complete frame, so at most one partial frame
    // (< kMaxFrameSize bytes) is buffered and a chunk always fits.
    const std::size_t n = stream_->read(chunk);
    if (n == 0) return HostRequest::end_of_stream;
    (void)decoder_.write(std::span<const std::uint8_t>(chunk.data(), n));
  }
}

void LinkBoard::send_hello_ack(const link::HelloAckMsg& ack) { send(ack); }
void LinkBoard::send_mission_ack(const link::MissionAckMsg& ack) { send(ack); }
void LinkBoard::send_command() { send(command_); }
void LinkBoard::resend_command() { send(command_); }

bool LinkBoard::poll_bytes(link::ReadingBytes& out) {
  if (!reading_pending_) return false;
  out = tick_.reading;
  reading_pending_ = false;
  return true;
}

Status LinkBoard::apply(std::uint32_t action) {
  command_.acted = true;
  command_.action = action;
  return Status::ok;
}

void LinkBoard::hold() {
  command_.acted = false;
  command_.action = 0;
}

void LinkBoard::record(const hal::StepRecord& record) { send(record); }

void LinkBoard::log(hal::LogLevel level, const char* message) { send(link::make_log(level, message)); }

}  // namespace sextant::firmware
