// libFuzzer target for the mission upload's decoders: the chunk and ack
// message decoders, the firmware's staging of chunks (link/mission_upload.hpp)
// and the beacon mission's decoder and field checks
// (apps/beacon/include/sextant/beacon/mission_codec.hpp). Besides "no crash,
// no undefined behaviour" it checks, for any input:
//  - the input as a mission's bytes: a mission the checks accept encodes back
//    to exactly those bytes, under the profile's capacities too when it fits
//    them, and any check's refusal names a field of the table;
//  - the input as a byte stream of frames: the chunk frames in it go through
//    the staging; a complete upload is checked like the above, and every
//    decoded chunk and ack re-encodes to the same payload.
// Built with clang's -fsanitize=fuzzer by tests/fuzz/CMakeLists.txt; replayed
// over the corpus by an ordinary test (replay_main.cpp) in every host build.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "sextant/beacon/firmware_profiles.hpp"
#include "sextant/beacon/mission_codec.hpp"
#include "sextant/link/frame.hpp"
#include "sextant/link/mission_upload.hpp"

namespace {

using namespace sextant;

void require(bool condition) {
  if (!condition) std::abort();
}

void check_mission(std::uint8_t format, std::span<const std::uint8_t> bytes) {
  beacon::Scenario out;
  const firmware::MissionCheck check = beacon::decode_mission(format, bytes, beacon::MissionCapacity{}, out);
  if (!check.ok) {
    require(check.field < beacon::kNumMissionFields);
    return;
  }
  std::array<std::uint8_t, beacon::kMaxMissionBytes> again{};
  const std::size_t n = beacon::encode_mission(out, again);
  require(n == bytes.size());
  for (std::size_t i = 0; i < n; ++i) require(again[i] == bytes[i]);
  // The mcu profile holds less: the same bytes pass there exactly when the counts fit.
  beacon::Scenario mcu;
  const bool fits = beacon::over_capacity(out, beacon::McuFirmware::kMissionCapacity) == beacon::MissionField::none;
  require(beacon::decode_mission(format, bytes, beacon::McuFirmware::kMissionCapacity, mcu).ok == fits);
}

template <typename Message>
void require_reencodes(const link::Frame& f, const Message& m) {
  std::array<std::uint8_t, link::kMaxPayload> payload{};
  const std::size_t n = link::encode(m, payload);
  require(n == f.length);
  for (std::size_t i = 0; i < n; ++i) require(payload[i] == f.payload[i]);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> input(data, size);
  if (size <= beacon::kMaxMissionBytes) check_mission(beacon::kMissionFormat, input);

  link::FrameDecoder decoder;
  link::MissionAssembler assembler;
  link::Frame f;
  std::size_t pos = 0;
  for (;;) {
    if (!decoder.next(f)) {
      if (pos == size) break;
      pos += decoder.write(input.subspan(pos));
      continue;
    }
    if (f.type == static_cast<std::uint8_t>(link::MessageType::mission_ack)) {
      link::MissionAckMsg ack;
      if (link::decode(f, ack) == Status::ok) require_reencodes(f, ack);
      continue;
    }
    link::MissionChunkMsg chunk;
    if (link::decode(f, chunk) != Status::ok) continue;
    require_reencodes(f, chunk);
    link::MissionResult why = link::MissionResult::accepted;
    switch (assembler.feed(chunk, why)) {
      case link::MissionAssembler::Progress::incomplete: break;
      case link::MissionAssembler::Progress::failed: require(why != link::MissionResult::accepted); break;
      case link::MissionAssembler::Progress::complete:
        require(why == link::MissionResult::accepted);
        require(!assembler.bytes().empty() && assembler.bytes().size() <= link::kMaxMissionBytes);
        check_mission(assembler.format(), assembler.bytes());
        break;
    }
  }
  return 0;
}
