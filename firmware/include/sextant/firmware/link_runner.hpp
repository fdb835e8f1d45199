#pragma once
// The firmware image's main loop, the same on every board and for every
// application: answer the host's hello with the profile, then one mission
// cycle per tick until shutdown. Storage is static (the planner's pool is the
// biggest part); nothing on the heap. Returns the program's exit code: 0
// after a shutdown, 1 when the stream ended without one, 2 when the mission
// could not start.
//
// `Firmware` is an application's firmware profile (firmware/profile.hpp):
// its adapter, planner, capacities and settings.
#include "sextant/firmware/link_board.hpp"
#include "sextant/firmware/mission_loop.hpp"
#include "sextant/firmware/profile.hpp"

namespace sextant::firmware {

template <FirmwareProfile Firmware>
class LinkRunner {
 public:
  using Adapter = typename Firmware::Adapter;
  using Loop = MissionLoop<Adapter, typename Firmware::Planner, Firmware::kMaxFilterParticles>;

  LinkRunner(Adapter& adapter, ByteStream& stream)
      : board_(stream),
        sensor_(board_),
        config_(Firmware::config()),
        loop_(adapter, config_, planner_, hal::Hal<typename Adapter::Reading>{sensor_, board_, board_, board_}) {}

  int run() {
    bool started = false;
    for (;;) {
      switch (board_.wait()) {
        case HostRequest::hello: {
          started = loop_.start(board_.hello().seed) == Status::ok;
          link::HelloAckMsg ack;
          ack.particles = static_cast<std::uint32_t>(config_.filter_particles);
          ack.obs_samples = static_cast<std::uint32_t>(config_.planner.obs_samples);
          ack.depth = static_cast<std::uint32_t>(config_.planner.depth);
          ack.workspace_bytes = static_cast<std::uint32_t>(workspace_bytes());
          board_.send_hello_ack(ack);
          if (!started) {
            board_.log(hal::LogLevel::error, "mission settings out of range: not started");
            return 2;
          }
          break;
        }
        case HostRequest::tick:
          if (!started) break;  // a tick before any hello: nothing to run yet
          (void)loop_.cycle();
          board_.send_command();
          break;
        case HostRequest::repeated_tick:
          if (started) board_.resend_command();
          break;
        case HostRequest::shutdown: return 0;
        case HostRequest::end_of_stream: return 1;
      }
    }
  }

  // The mission's whole state: planner (with its pool), loop (belief) and board (link buffers).
  static constexpr std::size_t workspace_bytes() { return sizeof(LinkRunner); }

 private:
  LinkBoard board_;
  LinkSensor<typename Adapter::Reading, Adapter> sensor_;
  MissionConfig config_;
  typename Firmware::Planner planner_{};
  Loop loop_;
};

}  // namespace sextant::firmware
