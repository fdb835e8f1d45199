#pragma once
// The messages of the processor-in-the-loop link (payloads of link frames).
//
//   host -> firmware: hello (start a mission, optionally with a planning
//                     deadline), tick (one step: the time and
//                     the reading that arrived, if any), shutdown,
//                     mission_chunk (a part of an uploaded mission;
//                     mission_upload.hpp)
//   firmware -> host: hello_ack (protocol and profile), command (the
//                     actuator's action or a hold), telemetry (one record per
//                     step), log, mission_ack (the answer to an upload)
//
// The messages know no application: a reading travels as the bytes of the
// application's reading codec (at most kMaxReadingBytes), with its time and
// validity flag; telemetry carries the loop's generic step record.
//
// One tick, one command: the host waits for the command of step k before it
// moves the world (lock-step, so a run is reproducible).
// decode_* return invalid_argument for a frame of another type, a payload of
// the wrong size or a field out of range; a decoded message is well-formed,
// not necessarily sensible (e.g. a reading may hold NaN).
#include <array>
#include <cstdint>
#include <span>

#include "sextant/base/status.hpp"
#include "sextant/hal/telemetry.hpp"
#include "sextant/link/frame.hpp"

namespace sextant::link {

enum class MessageType : std::uint8_t {
  hello = 1,
  hello_ack = 2,
  tick = 3,
  command = 4,
  telemetry = 5,
  log = 6,
  shutdown = 7,
  mission_chunk = 8,
  mission_ack = 9,
};

struct HelloMsg {
  std::uint64_t seed = 0;       // the mission's random seed (filter and planner)
  std::uint32_t max_steps = 0;  // the host stops after this many ticks
  // The planning deadline of each cycle on the firmware's planning clock, in
  // microseconds; 0: the firmware profile's own. It travels only when it is
  // not 0 (a 20-byte hello instead of 12), so that a hello without it is the
  // one an image built before the field decodes, and every payload has one
  // encoding (a 20-byte hello carrying 0 is refused).
  std::uint64_t plan_budget_us = 0;
};

// The longest application or profile name a hello_ack carries.
inline constexpr std::size_t kMaxImageName = 15;

struct HelloAckMsg {
  std::uint8_t protocol_version = kProtocolVersion;
  std::uint32_t particles = 0;        // the firmware's profile: filter particles N
  std::uint32_t obs_samples = 0;      // planner observation samples C
  std::uint32_t depth = 0;            // planner depth
  std::uint32_t workspace_bytes = 0;  // sizeof the mission's whole state
  // Which application and firmware profile the image runs (NUL-terminated,
  // each 1 to kMaxImageName characters), so that a host flying another
  // problem refuses the image instead of sending it readings it would
  // misread. The pair travels only when the application is named (17 bytes
  // without it, the ack of an image built before the field, which ran
  // beacon); a named application with an empty profile cannot be encoded.
  std::array<char, kMaxImageName + 1> application{};
  std::array<char, kMaxImageName + 1> profile{};
};

// Copies `name` into an ack's name field; false (the field left empty) when
// it is null, empty or longer than kMaxImageName.
bool set_image_name(std::array<char, kMaxImageName + 1>& field, const char* name);

inline constexpr std::size_t kMaxReadingBytes = 64;

// A reading as bytes: what the application's codec wrote, plus the HAL's
// timestamp and validity flag.
struct ReadingBytes {
  std::array<std::uint8_t, kMaxReadingBytes> bytes{};
  std::uint8_t size = 0;
  std::uint64_t timestamp_us = 0;
  bool valid = false;
};

struct TickMsg {
  std::uint32_t step = 0;
  std::uint64_t time_us = 0;  // the host's (simulated) clock
  bool has_reading = false;
  ReadingBytes reading{};  // meaningful when has_reading
};

struct CommandMsg {
  std::uint32_t step = 0;
  bool acted = false;  // false: hold still
  std::uint32_t action = 0;
};

inline constexpr std::size_t kMaxLogText = 80;
struct LogMsg {
  hal::LogLevel level = hal::LogLevel::info;
  std::array<char, kMaxLogText + 1> text{};  // NUL-terminated
};

// Payload encoders: return the payload size (0 if `out` is too small).
std::size_t encode(const HelloMsg& m, std::span<std::uint8_t> out);
std::size_t encode(const HelloAckMsg& m, std::span<std::uint8_t> out);
std::size_t encode(const TickMsg& m, std::span<std::uint8_t> out);
std::size_t encode(const CommandMsg& m, std::span<std::uint8_t> out);
std::size_t encode(const hal::StepRecord& m, std::span<std::uint8_t> out);
std::size_t encode(const LogMsg& m, std::span<std::uint8_t> out);

Status decode(const Frame& f, HelloMsg& m);
Status decode(const Frame& f, HelloAckMsg& m);
Status decode(const Frame& f, TickMsg& m);
Status decode(const Frame& f, CommandMsg& m);
Status decode(const Frame& f, hal::StepRecord& m);
Status decode(const Frame& f, LogMsg& m);

// The frame type each message travels in.
constexpr MessageType type_of(const HelloMsg&) { return MessageType::hello; }
constexpr MessageType type_of(const HelloAckMsg&) { return MessageType::hello_ack; }
constexpr MessageType type_of(const TickMsg&) { return MessageType::tick; }
constexpr MessageType type_of(const CommandMsg&) { return MessageType::command; }
constexpr MessageType type_of(const hal::StepRecord&) { return MessageType::telemetry; }
constexpr MessageType type_of(const LogMsg&) { return MessageType::log; }

// Copies `text` into a log message, truncating to kMaxLogText characters.
LogMsg make_log(hal::LogLevel level, const char* text);

// Encodes a message into a whole frame. Returns the frame size (0 on failure).
template <typename Message>
std::size_t encode_message(const Message& m, std::uint16_t sequence, std::span<std::uint8_t> out) {
  std::array<std::uint8_t, kMaxPayload> payload{};
  const std::size_t n = encode(m, payload);
  if (n == 0) return 0;
  return encode_frame(static_cast<std::uint8_t>(type_of(m)), sequence, std::span<const std::uint8_t>(payload.data(), n),
                      out);
}

// A frame with no payload (shutdown).
std::size_t encode_shutdown(std::uint16_t sequence, std::span<std::uint8_t> out);

}  // namespace sextant::link
