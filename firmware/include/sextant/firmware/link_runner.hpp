#pragma once
// The firmware image's main loop, the same on every board and for every
// application: answer the host's hello with the profile, then one mission
// cycle per tick until shutdown. Storage is static (the planner's pool is the
// biggest part); nothing on the heap. Returns the program's exit code: 0
// after a shutdown, 1 when the stream ended without one, 2 when the mission
// could not start.
//
// Missions uploaded over the link (link/mission_upload.hpp): the chunks are
// staged; a complete upload is decoded and checked by the application into
// a staging mission, and only a mission that passes every check replaces the
// pending one (accepted). A pending mission is flown from the next hello on:
// an upload in the middle of a mission is accepted or rejected the same way
// but changes nothing of the mission in flight. A rejected upload leaves the
// pending and the flying missions as they were. Before any upload the image
// flies the application's built-in mission.
//
// `Firmware` is an application's firmware profile (firmware/profile.hpp):
// its adapter, planner, capacities and settings.
#include "sextant/firmware/link_board.hpp"
#include "sextant/firmware/mission_loop.hpp"
#include "sextant/firmware/profile.hpp"
#include "sextant/link/mission_upload.hpp"

namespace sextant::firmware {

// The runner's storage for uploaded missions: none for an application that
// takes none.
template <typename Firmware, bool = TakesMissions<Firmware>>
struct MissionSlots {};
template <typename Firmware>
struct MissionSlots<Firmware, true> {
  using Mission = typename Firmware::Adapter::Mission;
  link::MissionAssembler assembler;
  Mission staging{};  // decoded and checked here first
  Mission pending{};  // accepted, flown from the next hello
  Mission active{};   // the mission in flight (once one was uploaded)
  bool has_pending = false;
};

template <FirmwareProfile Firmware>
class LinkRunner {
 public:
  using Adapter = typename Firmware::Adapter;
  using Loop = MissionLoop<Adapter, typename Firmware::Planner, Firmware::kMaxFilterParticles>;

  // `plan_clock`: the board's own monotonic clock (a hardware timer), on
  // which each planning session's deadline runs and is timed (telemetry's
  // plan_time_us). Without one the planner runs on the link's clock, the
  // host's tick time, which stands still during a cycle: planning then ends
  // by its iteration budget only. The mission's own times (sensor timeout,
  // readings' age, telemetry time) are the host's tick time either way.
  LinkRunner(Adapter& adapter, ByteStream& stream, const hal::Clock* plan_clock = nullptr)
      : adapter_(&adapter),
        board_(stream),
        sensor_(board_),
        config_(Firmware::config()),
        loop_(adapter, config_, planner_, hal::Hal<typename Adapter::Reading>{sensor_, board_, board_, board_},
              plan_clock != nullptr ? *plan_clock : static_cast<const hal::Clock&>(board_)) {}

  // `application`: the name the application registered for the images
  // (firmware/image.hpp's kImageApplication), which each hello_ack carries
  // with the profile's kName so that the host can refuse an image of another
  // application; null sends neither (the ack of an image before the names).
  int run(const char* application = nullptr) {
    bool started = false;
    for (;;) {
      switch (board_.wait()) {
        case HostRequest::hello: {
          commit_pending();
          // The host's deadline for this mission, or the profile's own.
          const std::uint64_t budget = board_.hello().plan_budget_us;
          (void)loop_.set_plan_budget_us(budget != 0 ? budget : config_.plan_budget_us);
          started = loop_.start(board_.hello().seed) == Status::ok;
          link::HelloAckMsg ack;
          ack.particles = static_cast<std::uint32_t>(config_.filter_particles);
          ack.obs_samples = static_cast<std::uint32_t>(config_.planner.obs_samples);
          ack.depth = static_cast<std::uint32_t>(config_.planner.depth);
          ack.workspace_bytes = static_cast<std::uint32_t>(workspace_bytes());
          if (link::set_image_name(ack.application, application) &&
              !link::set_image_name(ack.profile, Firmware::kName)) {
            ack.application = {};  // a profile name the ack cannot carry: neither travels
          }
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
        case HostRequest::mission_chunk: take_chunk(); break;
        case HostRequest::shutdown: return 0;
        case HostRequest::end_of_stream: return 1;
      }
    }
  }

  // Plans on `workers` (their executor's threads) from the next tick on;
  // null: serially (MissionLoop::use_workers).
  void use_workers(typename Loop::Workers* workers) { loop_.use_workers(workers); }

  // The mission's whole state: planner (with its pool), loop (belief) and board (link buffers).
  static constexpr std::size_t workspace_bytes() { return sizeof(LinkRunner); }

 private:
  void take_chunk() {
    const link::MissionChunkMsg& chunk = board_.mission_chunk();
    link::MissionAckMsg ack;
    ack.upload = chunk.upload;
    if constexpr (TakesMissions<Firmware>) {
      switch (missions_.assembler.feed(chunk, ack.result)) {
        case link::MissionAssembler::Progress::incomplete: return;
        case link::MissionAssembler::Progress::failed: break;
        case link::MissionAssembler::Progress::complete: {
          const MissionCheck check = Adapter::decode_mission(missions_.assembler.format(), missions_.assembler.bytes(),
                                                             Firmware::kMissionCapacity, missions_.staging);
          if (check.ok) {
            missions_.pending = missions_.staging;
            missions_.has_pending = true;
            ack.result = link::MissionResult::accepted;
          } else {
            ack.result = link::MissionResult::rejected_field;
            ack.field = check.field;
            ack.index = check.index;
          }
          break;
        }
      }
    } else {
      if (chunk.index != 0) return;  // one answer per upload
      ack.result = link::MissionResult::not_supported;
    }
    board_.send_mission_ack(ack);
  }

  // An accepted upload becomes the mission that the next start flies.
  void commit_pending() {
    if constexpr (TakesMissions<Firmware>) {
      if (!missions_.has_pending) return;
      missions_.active = missions_.pending;
      missions_.has_pending = false;
      adapter_->use_mission(missions_.active);
    }
  }

  Adapter* adapter_;
  LinkBoard board_;
  LinkSensor<typename Adapter::Reading, Adapter> sensor_;
  MissionConfig config_;
  typename Firmware::Planner planner_{};
  Loop loop_;
  MissionSlots<Firmware> missions_;
};

}  // namespace sextant::firmware
