// The firmware's main loop behind the link, fed from memory: the host's
// frames with garbage, a truncated frame and a repeated tick among them.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "alloc_guard.hpp"
#include "sextant/beacon/firmware_profiles.hpp"
#include "sextant/firmware/link_runner.hpp"

using namespace sextant;
using namespace sextant::firmware;

namespace {

// Host -> firmware bytes are scripted; firmware -> host bytes are collected.
class MemoryStream final : public hal::ByteStream {
 public:
  std::vector<std::uint8_t> input;
  std::vector<std::uint8_t> output;
  std::size_t read(std::span<std::uint8_t> out) override {
    std::size_t n = 0;
    while (n < out.size() && pos_ < input.size() && n < 7) out[n++] = input[pos_++];  // small, odd chunks
    return n;
  }
  void write(std::span<const std::uint8_t> bytes) override { output.insert(output.end(), bytes.begin(), bytes.end()); }

 private:
  std::size_t pos_ = 0;
};

template <typename Message>
void put(std::vector<std::uint8_t>& v, const Message& m, std::uint16_t seq, std::size_t keep = 0) {
  std::array<std::uint8_t, link::kMaxFrameSize> buf{};
  const std::size_t n = link::encode_message(m, seq, buf);
  REQUIRE(n > 0);
  v.insert(v.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(keep == 0 ? n : keep));
}

link::TickMsg tick(std::uint32_t step, const beacon::Scenario& mission) {
  link::TickMsg t;
  t.step = step;
  t.time_us = 1'000'000ull * step;
  if (step > 0) {
    t.has_reading = true;
    beacon::BeaconReading r;
    r.measurement = {mission.true_start.x - mission.model.beacons[0].x + 0.01 * step,
                     mission.true_start.y - mission.model.beacons[0].y};
    t.reading.size = static_cast<std::uint8_t>(beacon::encode_reading(r, t.reading.bytes));
    t.reading.timestamp_us = t.time_us;
    t.reading.valid = true;
  }
  return t;
}

}  // namespace

TEST_CASE("the firmware loop answers hello and ticks, ignores garbage and repeats, ends on shutdown") {
  static const beacon::Scenario mission = beacon::default_scenario();
  static MemoryStream stream;
  static beacon::MissionAdapter adapter(mission);
  static LinkRunner<beacon::McuFirmware> runner(adapter, stream);
  std::vector<std::uint8_t>& in = stream.input;
  const std::uint8_t garbage[] = {0x00, 0xA5, 0x17, 0xA5, 0x5A, 0x01};
  in.insert(in.end(), garbage, garbage + sizeof(garbage));
  put(in, link::HelloMsg{42, 3}, 0);
  put(in, tick(0, mission), 1);
  put(in, tick(1, mission), 2, 20);  // truncated: lost on the way
  put(in, tick(1, mission), 3);      // sent again, whole
  put(in, tick(1, mission), 3);      // repeated frame
  put(in, tick(2, mission), 4);
  std::array<std::uint8_t, link::kMaxFrameSize> shutdown{};
  const std::size_t n = link::encode_shutdown(5, shutdown);
  in.insert(in.end(), shutdown.begin(), shutdown.begin() + static_cast<std::ptrdiff_t>(n));

  stream.output.reserve(8192);  // the test's own buffer must not allocate inside the guard
  int code = -1;
  {
    test::AllocationGuard guard;
    code = runner.run("beacon");
    CHECK(guard.allocations() == 0);
  }
  CHECK(code == 0);

  REQUIRE(stream.output.size() < 8192);
  link::FrameDecoder decoder;
  link::Frame f;
  int acks = 0, telemetry = 0;
  std::vector<std::uint32_t> command_steps;
  std::size_t pos = 0;
  for (;;) {
    if (!decoder.next(f)) {
      if (pos == stream.output.size()) break;
      pos += decoder.write(std::span<const std::uint8_t>(stream.output).subspan(pos));
      continue;
    }
    if (f.type == static_cast<std::uint8_t>(link::MessageType::hello_ack)) {
      link::HelloAckMsg ack;
      REQUIRE(link::decode(f, ack) == Status::ok);
      CHECK(ack.particles == static_cast<std::uint32_t>(beacon::McuFirmware::config().filter_particles));
      CHECK(ack.workspace_bytes == LinkRunner<beacon::McuFirmware>::workspace_bytes());
      // The image's names: the application the runner was given, the profile's own.
      CHECK(std::string(ack.application.data()) == "beacon");
      CHECK(std::string(ack.profile.data()) == "mcu");
      ++acks;
    } else if (f.type == static_cast<std::uint8_t>(link::MessageType::telemetry)) {
      ++telemetry;
    } else if (f.type == static_cast<std::uint8_t>(link::MessageType::command)) {
      link::CommandMsg c;
      REQUIRE(link::decode(f, c) == Status::ok);
      command_steps.push_back(c.step);
    }
  }
  CHECK(acks == 1);
  CHECK(telemetry == 3);  // one cycle per fresh tick: the repeat did not run a cycle
  // The repeated tick is answered by resending step 1's command.
  CHECK(command_steps == std::vector<std::uint32_t>{0, 1, 1, 2});
}
