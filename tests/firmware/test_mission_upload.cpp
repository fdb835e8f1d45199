// Missions uploaded over the link: the beacon mission's codec and its
// field-by-field check, the chunks' staging, and the firmware's main loop
// answering uploads (accepted, rejected naming the field, broken frames)
// while the previous mission stays in force.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "sextant/beacon/firmware_profiles.hpp"
#include "sextant/beacon/mission_codec.hpp"
#include "sextant/firmware/link_runner.hpp"
#include "sextant/link/mission_upload.hpp"

using namespace sextant;
using beacon::MissionField;

namespace {

// A mission unlike the built-in one: another goal, two beacons, one
// obstacle, three actions, a wider start.
beacon::Scenario other_mission() {
  beacon::Scenario m = beacon::default_scenario();
  m.model.goal = {-3.0, 4.0};
  m.model.beacons.clear();
  (void)m.model.beacons.push_back({-2.0, 2.0});
  (void)m.model.beacons.push_back({0.5, 4.5});
  m.model.obstacles.clear();
  (void)m.model.obstacles.push_back({{-1.5, 2.0}, 0.7, 30.0});
  m.model.actions.clear();
  (void)m.model.actions.push_back({-1.0, 0.0});
  (void)m.model.actions.push_back({0.0, 1.0});
  (void)m.model.actions.push_back({0.5, 0.5});
  m.model.noise_law = beacon::NoiseLaw::constant;
  m.initial_cov[0][0] = 0.16;
  m.initial_cov[0][1] = m.initial_cov[1][0] = 0.02;
  m.steps = 14;
  m.goal_radius = 0.6;
  return m;
}

std::vector<std::uint8_t> bytes_of(const beacon::Scenario& m) {
  std::vector<std::uint8_t> out(beacon::kMaxMissionBytes);
  out.resize(beacon::encode_mission(m, out));
  REQUIRE(!out.empty());
  return out;
}

firmware::MissionCheck check_bytes(const std::vector<std::uint8_t>& bytes,
                                   const beacon::MissionCapacity& capacity = beacon::MissionCapacity{}) {
  beacon::Scenario out;
  return beacon::decode_mission(beacon::kMissionFormat, bytes, capacity, out);
}

firmware::MissionCheck check_mission(const beacon::Scenario& m,
                                     const beacon::MissionCapacity& capacity = beacon::MissionCapacity{}) {
  return check_bytes(bytes_of(m), capacity);
}

void same_mission(const beacon::Scenario& a, const beacon::Scenario& b) {
  REQUIRE(a.model.beacons.size() == b.model.beacons.size());
  for (std::size_t i = 0; i < a.model.beacons.size(); ++i) {
    CHECK(a.model.beacons[i].x == b.model.beacons[i].x);
    CHECK(a.model.beacons[i].y == b.model.beacons[i].y);
  }
  REQUIRE(a.model.obstacles.size() == b.model.obstacles.size());
  for (std::size_t i = 0; i < a.model.obstacles.size(); ++i) {
    CHECK(a.model.obstacles[i].center.x == b.model.obstacles[i].center.x);
    CHECK(a.model.obstacles[i].center.y == b.model.obstacles[i].center.y);
    CHECK(a.model.obstacles[i].radius == b.model.obstacles[i].radius);
    CHECK(a.model.obstacles[i].penalty == b.model.obstacles[i].penalty);
  }
  REQUIRE(a.model.actions.size() == b.model.actions.size());
  for (std::size_t i = 0; i < a.model.actions.size(); ++i) {
    CHECK(a.model.actions[i].x == b.model.actions[i].x);
    CHECK(a.model.actions[i].y == b.model.actions[i].y);
  }
  CHECK(a.model.goal.x == b.model.goal.x);
  CHECK(a.model.goal.y == b.model.goal.y);
  CHECK(a.model.reward_scale == b.model.reward_scale);
  CHECK(a.model.goal_epsilon == b.model.goal_epsilon);
  CHECK(a.model.motion_noise_var == b.model.motion_noise_var);
  CHECK(a.model.noise_law == b.model.noise_law);
  CHECK(a.model.noise_base_var == b.model.noise_base_var);
  CHECK(a.model.discount == b.model.discount);
  CHECK(a.initial_mean.x == b.initial_mean.x);
  CHECK(a.initial_mean.y == b.initial_mean.y);
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) CHECK(a.initial_cov[i][j] == b.initial_cov[i][j]);
  }
  CHECK(a.true_start.x == b.true_start.x);
  CHECK(a.true_start.y == b.true_start.y);
  CHECK(a.steps == b.steps);
  CHECK(a.goal_radius == b.goal_radius);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

TEST_CASE("a mission encodes and decodes to the same mission, within one upload's staging") {
  for (const beacon::Scenario& m : {beacon::default_scenario(), other_mission()}) {
    const std::vector<std::uint8_t> bytes = bytes_of(m);
    CHECK(bytes.size() <= beacon::kMaxMissionBytes);
    beacon::Scenario back;
    const firmware::MissionCheck c = beacon::decode_mission(beacon::kMissionFormat, bytes, {}, back);
    CHECK(c.ok);
    same_mission(m, back);
  }
  // The longest mission the table allows is kMaxMissionBytes long.
  beacon::Scenario full = beacon::default_scenario();
  while (full.model.beacons.size() < beacon::kMaxBeacons) (void)full.model.beacons.push_back({1.0, 1.0});
  while (full.model.obstacles.size() < beacon::kMaxObstacles)
    (void)full.model.obstacles.push_back({{9.0, 9.0}, 1.0, 1.0});
  CHECK(bytes_of(full).size() == beacon::kMaxMissionBytes);
  CHECK(check_mission(full).ok);
}

TEST_CASE("each field out of its range is refused by name, and the element's index") {
  struct Case {
    const char* what;
    MissionField field;
    std::uint16_t index;
    void (*mutate)(beacon::Scenario&);
  };
  const std::uint16_t none = firmware::kNoFieldIndex;
  const Case cases[] = {
      {"no beacons", MissionField::beacons, none, [](beacon::Scenario& m) { m.model.beacons.clear(); }},
      {"beacon far away", MissionField::beacon, 1, [](beacon::Scenario& m) { m.model.beacons[1].x = 2e6; }},
      {"beacon NaN", MissionField::beacon, 0, [](beacon::Scenario& m) { m.model.beacons[0].y = kNaN; }},
      {"obstacle center inf", MissionField::obstacle_center, 0,
       [](beacon::Scenario& m) { m.model.obstacles[0].center.x = kInf; }},
      {"obstacle radius 0", MissionField::obstacle_radius, 0,
       [](beacon::Scenario& m) { m.model.obstacles[0].radius = 0.0; }},
      {"obstacle radius 2e6", MissionField::obstacle_radius, 0,
       [](beacon::Scenario& m) { m.model.obstacles[0].radius = 2e6; }},
      {"obstacle penalty negative", MissionField::obstacle_penalty, 0,
       [](beacon::Scenario& m) { m.model.obstacles[0].penalty = -1.0; }},
      {"goal inf", MissionField::goal_position, none, [](beacon::Scenario& m) { m.model.goal.y = kInf; }},
      {"reward scale 2e9", MissionField::goal_reward_scale, none,
       [](beacon::Scenario& m) { m.model.reward_scale = 2e9; }},
      {"reward scale negative", MissionField::goal_reward_scale, none,
       [](beacon::Scenario& m) { m.model.reward_scale = -1.0; }},
      {"epsilon 0", MissionField::goal_epsilon, none, [](beacon::Scenario& m) { m.model.goal_epsilon = 0.0; }},
      {"motion noise 0", MissionField::motion_noise_var, none,
       [](beacon::Scenario& m) { m.model.motion_noise_var = 0.0; }},
      {"motion noise 101", MissionField::motion_noise_var, none,
       [](beacon::Scenario& m) { m.model.motion_noise_var = 101.0; }},
      {"noise law 3", MissionField::noise_law, none,
       [](beacon::Scenario& m) { m.model.noise_law = static_cast<beacon::NoiseLaw>(3); }},
      {"base var 0", MissionField::noise_base_var, none, [](beacon::Scenario& m) { m.model.noise_base_var = 0.0; }},
      {"initial mean far", MissionField::initial_mean, none, [](beacon::Scenario& m) { m.initial_mean.x = -2e6; }},
      {"cov entry 2e6", MissionField::initial_cov, none, [](beacon::Scenario& m) { m.initial_cov[1][1] = 2e6; }},
      {"cov not positive definite", MissionField::initial_cov, none,
       [](beacon::Scenario& m) { m.initial_cov[1][1] = -0.09; }},
      {"cov not symmetric", MissionField::initial_cov, none, [](beacon::Scenario& m) { m.initial_cov[0][1] = 0.01; }},
      {"true start NaN", MissionField::true_start, none, [](beacon::Scenario& m) { m.true_start.x = kNaN; }},
      {"no actions", MissionField::actions, none, [](beacon::Scenario& m) { m.model.actions.clear(); }},
      {"action 1e7", MissionField::action, 2, [](beacon::Scenario& m) { m.model.actions[2].y = 1e7; }},
      {"steps 0", MissionField::steps, none, [](beacon::Scenario& m) { m.steps = 0; }},
      {"steps 1001", MissionField::steps, none, [](beacon::Scenario& m) { m.steps = 1001; }},
      {"goal radius 0", MissionField::goal_radius, none, [](beacon::Scenario& m) { m.goal_radius = 0.0; }},
      {"discount 0", MissionField::discount, none, [](beacon::Scenario& m) { m.model.discount = 0.0; }},
      {"discount 1.5", MissionField::discount, none, [](beacon::Scenario& m) { m.model.discount = 1.5; }},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    beacon::Scenario m = beacon::default_scenario();
    (void)m.model.beacons.push_back({-1.0, 2.0});
    c.mutate(m);
    const firmware::MissionCheck check = check_mission(m);
    CHECK_FALSE(check.ok);
    CHECK(check.field == static_cast<std::uint16_t>(c.field));
    CHECK(check.index == c.index);
  }
}

TEST_CASE("counts beyond the table or the profile's capacity, another format, missing or extra bytes") {
  const std::vector<std::uint8_t> good = bytes_of(beacon::default_scenario());
  // The beacon count is the first byte: 9 is beyond the table's 8.
  std::vector<std::uint8_t> bytes = good;
  bytes[0] = 9;
  CHECK(check_bytes(bytes).field == static_cast<std::uint16_t>(MissionField::beacons));

  beacon::Scenario m = beacon::default_scenario();
  while (m.model.beacons.size() < 5) (void)m.model.beacons.push_back({1.0, 2.0});
  CHECK(check_mission(m).ok);
  const firmware::MissionCheck mcu = check_mission(m, beacon::McuFirmware::kMissionCapacity);
  CHECK(mcu.field == static_cast<std::uint16_t>(MissionField::beacons));
  CHECK(beacon::over_capacity(m, beacon::McuFirmware::kMissionCapacity) == MissionField::beacons);

  m = beacon::default_scenario();
  while (m.model.obstacles.size() < 9) (void)m.model.obstacles.push_back({{9.0, 9.0}, 1.0, 1.0});
  CHECK(check_mission(m).ok);
  CHECK(check_mission(m, beacon::McuFirmware::kMissionCapacity).field ==
        static_cast<std::uint16_t>(MissionField::obstacles));

  m = beacon::default_scenario();
  CHECK(check_mission(m, beacon::MissionCapacity{8, 16, 3}).field == static_cast<std::uint16_t>(MissionField::actions));

  beacon::Scenario out;
  CHECK(beacon::decode_mission(2, good, {}, out).field == static_cast<std::uint16_t>(MissionField::format));
  bytes = good;
  bytes.push_back(0);
  CHECK(check_bytes(bytes).field == static_cast<std::uint16_t>(MissionField::size));
  for (const std::size_t cut : {std::size_t{0}, std::size_t{1}, std::size_t{40}, good.size() - 1}) {
    bytes.assign(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(cut));
    CAPTURE(cut);
    CHECK(check_bytes(bytes).field == static_cast<std::uint16_t>(MissionField::size));
  }
}

TEST_CASE("the assembler stages chunks in order and refuses what does not belong") {
  const std::vector<std::uint8_t> mission = bytes_of(other_mission());
  const std::size_t count = link::mission_chunk_count(mission.size());
  REQUIRE(count >= 3);
  link::MissionAssembler a;
  link::MissionResult why = link::MissionResult::accepted;

  // In order: complete, the same bytes.
  for (std::size_t i = 0; i < count; ++i) {
    const auto p = a.feed(link::mission_chunk(mission, 1, 7, i), why);
    CHECK(p ==
          (i + 1 < count ? link::MissionAssembler::Progress::incomplete : link::MissionAssembler::Progress::complete));
  }
  CHECK(std::vector<std::uint8_t>(a.bytes().begin(), a.bytes().end()) == mission);

  // A chunk skipped, one of another upload, one of the wrong size.
  CHECK(a.feed(link::mission_chunk(mission, 1, 8, 0), why) == link::MissionAssembler::Progress::incomplete);
  CHECK(a.feed(link::mission_chunk(mission, 1, 8, 2), why) == link::MissionAssembler::Progress::failed);
  CHECK(why == link::MissionResult::bad_chunk);
  CHECK(a.feed(link::mission_chunk(mission, 1, 9, 0), why) == link::MissionAssembler::Progress::incomplete);
  CHECK(a.feed(link::mission_chunk(mission, 1, 10, 1), why) == link::MissionAssembler::Progress::failed);
  link::MissionChunkMsg shorter = link::mission_chunk(mission, 1, 11, 0);
  shorter.size = 10;
  CHECK(a.feed(shorter, why) == link::MissionAssembler::Progress::failed);
  CHECK(why == link::MissionResult::bad_chunk);

  // Bytes that do not match the upload's CRC, and a mission beyond the staging.
  for (std::size_t i = 0; i < count; ++i) {
    link::MissionChunkMsg c = link::mission_chunk(mission, 1, 12, i);
    c.crc = static_cast<std::uint16_t>(c.crc ^ 1u);
    const auto p = a.feed(c, why);
    if (i + 1 == count) {
      CHECK(p == link::MissionAssembler::Progress::failed);
      CHECK(why == link::MissionResult::bad_crc);
    }
  }
  link::MissionChunkMsg huge = link::mission_chunk(mission, 1, 13, 0);
  huge.total = static_cast<std::uint16_t>(link::kMaxMissionBytes + 1);
  CHECK(a.feed(huge, why) == link::MissionAssembler::Progress::failed);
  CHECK(why == link::MissionResult::too_large);
}

// ---------------------------------------------------------------------------
// The firmware's main loop, fed from memory. One runner for the whole binary
// (its planner is the biggest object of the image); each test case appends
// its frames and a shutdown and runs it again.

namespace {

class MemoryStream final : public hal::ByteStream {
 public:
  std::vector<std::uint8_t> input;
  std::vector<std::uint8_t> output;
  std::size_t read(std::span<std::uint8_t> out) override {
    std::size_t n = 0;
    while (n < out.size() && pos_ < input.size() && n < 11) out[n++] = input[pos_++];
    return n;
  }
  void write(std::span<const std::uint8_t> bytes) override { output.insert(output.end(), bytes.begin(), bytes.end()); }

 private:
  std::size_t pos_ = 0;
};

using Runner = firmware::LinkRunner<beacon::McuFirmware>;

struct Rig {
  MemoryStream stream;
  beacon::BeaconImage image;
  Runner runner{image.adapter, stream};
  std::uint16_t sequence = 100;
  std::uint16_t upload = 0;
  std::size_t read_from = 0;
};

Rig& rig() {
  static Rig r;
  return r;
}

template <typename Message>
void send(const Message& m, std::size_t keep = 0, std::size_t flip = 0) {
  Rig& r = rig();
  std::array<std::uint8_t, link::kMaxFrameSize> buf{};
  const std::size_t n = link::encode_message(m, r.sequence++, buf);
  REQUIRE(n > 0);
  if (flip > 0) buf[flip] = static_cast<std::uint8_t>(buf[flip] ^ 0x10u);
  r.stream.input.insert(r.stream.input.end(), buf.begin(),
                        buf.begin() + static_cast<std::ptrdiff_t>(keep == 0 ? n : keep));
}

// Every chunk of one upload.
void send_upload(const std::vector<std::uint8_t>& mission) {
  const std::uint16_t id = ++rig().upload;
  for (std::size_t i = 0; i < link::mission_chunk_count(mission.size()); ++i) {
    send(link::mission_chunk(mission, beacon::kMissionFormat, id, i));
  }
}

link::TickMsg tick(std::uint32_t step) {
  const beacon::Scenario m = beacon::default_scenario();
  link::TickMsg t;
  t.step = step;
  t.time_us = 1'000'000ull * step;
  if (step > 0) {
    beacon::BeaconReading reading;
    reading.measurement = {m.true_start.x - m.model.beacons[0].x + 0.3 * step, m.true_start.y - m.model.beacons[0].y};
    t.has_reading = true;
    t.reading.size = static_cast<std::uint8_t>(beacon::encode_reading(reading, t.reading.bytes));
    t.reading.timestamp_us = t.time_us;
    t.reading.valid = true;
  }
  return t;
}

struct Answers {
  std::vector<link::MissionAckMsg> acks;
  std::vector<link::CommandMsg> commands;
  int hello_acks = 0;
};

// Runs the frames sent so far (then a shutdown) and decodes the answers.
Answers run() {
  Rig& r = rig();
  std::array<std::uint8_t, link::kMaxFrameSize> buf{};
  const std::size_t n = link::encode_shutdown(r.sequence++, buf);
  r.stream.input.insert(r.stream.input.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
  REQUIRE(r.runner.run() == 0);
  Answers a;
  link::FrameDecoder decoder;
  link::Frame f;
  std::size_t pos = r.read_from;
  for (;;) {
    if (!decoder.next(f)) {
      if (pos == r.stream.output.size()) break;
      pos += decoder.write(std::span<const std::uint8_t>(r.stream.output).subspan(pos));
      continue;
    }
    if (f.type == static_cast<std::uint8_t>(link::MessageType::mission_ack)) {
      link::MissionAckMsg ack;
      REQUIRE(link::decode(f, ack) == Status::ok);
      a.acks.push_back(ack);
    } else if (f.type == static_cast<std::uint8_t>(link::MessageType::command)) {
      link::CommandMsg c;
      REQUIRE(link::decode(f, c) == Status::ok);
      a.commands.push_back(c);
    } else if (f.type == static_cast<std::uint8_t>(link::MessageType::hello_ack)) {
      ++a.hello_acks;
    }
  }
  r.read_from = r.stream.output.size();
  return a;
}

const beacon::Scenario& flying() { return rig().image.adapter.scenario(); }

}  // namespace

TEST_CASE("an upload is accepted, then flown from the next hello") {
  send_upload(bytes_of(other_mission()));
  Answers a = run();
  REQUIRE(a.acks.size() == 1);
  CHECK(a.acks[0].upload == rig().upload);
  CHECK(a.acks[0].result == link::MissionResult::accepted);
  // Accepted is not yet flown: no hello since.
  CHECK(flying().model.goal.x == 5.0);

  send(link::HelloMsg{3, 4});
  send(tick(0));
  a = run();
  CHECK(a.hello_acks == 1);
  REQUIRE(a.commands.size() == 1);
  same_mission(flying(), other_mission());
  CHECK(a.commands[0].action < 3);  // the uploaded mission has three actions

  // Back to the built-in mission for the cases below.
  send_upload(bytes_of(beacon::default_scenario()));
  send(link::HelloMsg{3, 4});
  a = run();
  REQUIRE(a.acks.size() == 1);
  CHECK(a.acks[0].result == link::MissionResult::accepted);
  same_mission(flying(), beacon::default_scenario());
}

TEST_CASE("a rejected upload names the field and leaves the previous mission in force") {
  // A pending upload, then a bad one: the pending one is what the next hello flies.
  send_upload(bytes_of(other_mission()));
  beacon::Scenario bad = other_mission();
  bad.model.obstacles[0].radius = -1.0;
  send_upload(bytes_of(bad));
  beacon::Scenario too_many = beacon::default_scenario();
  while (too_many.model.beacons.size() < 5) (void)too_many.model.beacons.push_back({1.0, 1.0});
  send_upload(bytes_of(too_many));  // within the table, beyond the mcu profile's capacity
  send(link::HelloMsg{3, 4});
  Answers a = run();
  REQUIRE(a.acks.size() == 3);
  CHECK(a.acks[0].result == link::MissionResult::accepted);
  CHECK(a.acks[1].result == link::MissionResult::rejected_field);
  CHECK(a.acks[1].field == static_cast<std::uint16_t>(MissionField::obstacle_radius));
  CHECK(a.acks[1].index == 0);
  CHECK(a.acks[2].result == link::MissionResult::rejected_field);
  CHECK(a.acks[2].field == static_cast<std::uint16_t>(MissionField::beacons));
  same_mission(flying(), other_mission());

  // Flying a mission, a bad upload: after the next hello the same mission flies.
  send_upload(bytes_of(bad));
  send(link::HelloMsg{3, 4});
  a = run();
  REQUIRE(a.acks.size() == 1);
  CHECK(a.acks[0].result == link::MissionResult::rejected_field);
  same_mission(flying(), other_mission());

  send_upload(bytes_of(beacon::default_scenario()));
  send(link::HelloMsg{3, 4});
  CHECK(run().acks[0].result == link::MissionResult::accepted);
}

TEST_CASE("a corrupted or truncated chunk frame fails the upload; a whole upload after it is taken") {
  const std::vector<std::uint8_t> mission = bytes_of(other_mission());
  const std::size_t count = link::mission_chunk_count(mission.size());
  REQUIRE(count >= 3);
  for (const bool corrupt : {true, false}) {
    CAPTURE(corrupt);
    const std::uint16_t id = ++rig().upload;
    for (std::size_t i = 0; i < count; ++i) {
      const link::MissionChunkMsg c = link::mission_chunk(mission, beacon::kMissionFormat, id, i);
      if (i == 1) {
        // A bit flipped in the payload (the frame's CRC fails), or the frame cut short.
        if (corrupt) send(c, 0, 30);
        else send(c, 40);
      } else {
        send(c);
      }
    }
    send(link::HelloMsg{3, 4});
    Answers a = run();
    // Chunk 1 never arrived: chunk 2 is out of order; the rest of that upload too.
    REQUIRE(!a.acks.empty());
    CHECK(a.acks[0].result == link::MissionResult::bad_chunk);
    for (const link::MissionAckMsg& ack : a.acks) CHECK(ack.result == link::MissionResult::bad_chunk);
    same_mission(flying(), beacon::default_scenario());
  }
  send_upload(mission);
  send(link::HelloMsg{3, 4});
  Answers a = run();
  REQUIRE(a.acks.size() == 1);
  CHECK(a.acks[0].result == link::MissionResult::accepted);
  same_mission(flying(), other_mission());

  send_upload(bytes_of(beacon::default_scenario()));
  send(link::HelloMsg{3, 4});
  CHECK(run().acks[0].result == link::MissionResult::accepted);
}

TEST_CASE("an upload in the middle of a mission changes nothing until the next hello") {
  // The mission without an upload.
  send(link::HelloMsg{11, 6});
  for (std::uint32_t k = 0; k < 4; ++k) send(tick(k));
  const Answers plain = run();
  REQUIRE(plain.commands.size() == 4);

  // The same mission with an upload after its second tick.
  send(link::HelloMsg{11, 6});
  send(tick(0));
  send(tick(1));
  send_upload(bytes_of(other_mission()));
  send(tick(2));
  send(tick(3));
  const Answers mid = run();
  REQUIRE(mid.acks.size() == 1);
  CHECK(mid.acks[0].result == link::MissionResult::accepted);
  REQUIRE(mid.commands.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(mid.commands[k].step == plain.commands[k].step);
    CHECK(mid.commands[k].acted == plain.commands[k].acted);
    CHECK(mid.commands[k].action == plain.commands[k].action);
  }
  same_mission(flying(), beacon::default_scenario());

  // The next hello flies the upload.
  send(link::HelloMsg{11, 6});
  (void)run();
  same_mission(flying(), other_mission());

  send_upload(bytes_of(beacon::default_scenario()));
  send(link::HelloMsg{3, 4});
  CHECK(run().acks[0].result == link::MissionResult::accepted);
}
