#pragma once
// The firmware image's main loop, the same on every board: answer the host's
// hello with the profile, then one mission cycle per tick until shutdown.
// Storage is static (the planner's pool is the biggest part); nothing on the
// heap. Returns the program's exit code: 0 after a shutdown, 1 when the
// stream ended without one, 2 when the mission could not start.
#include "sextant/firmware/link_board.hpp"
#include "sextant/firmware/mission.hpp"

namespace sextant::firmware {

template <typename Firmware>
class LinkRunner {
 public:
  using App = MissionApp<typename Firmware::Planner, Firmware::kFilterCapacity>;

  LinkRunner(const beacon::BeaconMission& mission, ByteStream& stream)
      : board_(stream), config_(Firmware::config()), app_(mission, config_, planner_, board_.hal()) {}

  int run() {
    bool started = false;
    for (;;) {
      switch (board_.wait()) {
        case HostRequest::hello: {
          started = app_.start(board_.hello().seed) == Status::ok;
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
          (void)app_.cycle();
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

  // The mission's whole state: planner (with its pool), app (belief) and board (link buffers).
  static constexpr std::size_t workspace_bytes() { return sizeof(LinkRunner); }

 private:
  LinkBoard board_;
  MissionConfig config_;
  typename Firmware::Planner planner_{};
  App app_;
};

}  // namespace sextant::firmware
