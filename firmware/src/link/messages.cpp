#include "sextant/link/messages.hpp"

#include "sextant/link/wire.hpp"

namespace sextant::link {
namespace {

std::size_t finish(const ByteWriter& w) { return w.ok() ? w.size() : 0; }

Status check(const Frame& f, MessageType type) {
  return f.type == static_cast<std::uint8_t>(type) ? Status::ok : Status::invalid_argument;
}
Status finish(const ByteReader& r) { return r.finished() ? Status::ok : Status::invalid_argument; }

// A hello's payload without the optional planning deadline: seed and max_steps.
constexpr std::size_t kHelloBaseSize = 8 + 4;
// A hello_ack's payload without the image's names: the version and four counts.
constexpr std::size_t kHelloAckBaseSize = 1 + 4 * 4;

// A name: its length (1 to kMaxImageName), then its characters (no NUL).
void put_name(ByteWriter& w, const std::array<char, kMaxImageName + 1>& name) {
  std::size_t n = 0;
  while (n < kMaxImageName && name[n] != '\0') ++n;
  w.u8(static_cast<std::uint8_t>(n));
  for (std::size_t i = 0; i < n; ++i) w.u8(static_cast<std::uint8_t>(name[i]));
}
void get_name(ByteReader& r, std::array<char, kMaxImageName + 1>& name) {
  const std::size_t n = r.u8();
  if (n == 0 || n > kMaxImageName) {
    r.fail();
    return;
  }
  for (std::size_t i = 0; r.ok() && i < n; ++i) {
    name[i] = static_cast<char>(r.u8());
    if (name[i] == '\0') r.fail();
  }
}

}  // namespace

std::size_t encode(const HelloMsg& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u64(m.seed);
  w.u32(m.max_steps);
  if (m.plan_budget_us != 0) w.u64(m.plan_budget_us);
  return finish(w);
}
Status decode(const Frame& f, HelloMsg& m) {
  if (check(f, MessageType::hello) != Status::ok) return Status::invalid_argument;
  ByteReader r(f.data());
  HelloMsg v;
  v.seed = r.u64();
  v.max_steps = r.u32();
  if (f.length > kHelloBaseSize) {
    v.plan_budget_us = r.u64();
    if (v.plan_budget_us == 0) r.fail();
  }
  if (finish(r) != Status::ok) return Status::invalid_argument;
  m = v;
  return Status::ok;
}

bool set_image_name(std::array<char, kMaxImageName + 1>& field, const char* name) {
  field = {};
  if (name == nullptr) return false;
  std::size_t n = 0;
  while (name[n] != '\0') {
    if (++n > kMaxImageName) return false;
  }
  if (n == 0) return false;
  for (std::size_t i = 0; i < n; ++i) field[i] = name[i];
  return true;
}

std::size_t encode(const HelloAckMsg& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u8(m.protocol_version);
  w.u32(m.particles);
  w.u32(m.obs_samples);
  w.u32(m.depth);
  w.u32(m.workspace_bytes);
  if (m.application[0] != '\0') {
    if (m.profile[0] == '\0') return 0;
    put_name(w, m.application);
    put_name(w, m.profile);
  }
  return finish(w);
}
Status decode(const Frame& f, HelloAckMsg& m) {
  if (check(f, MessageType::hello_ack) != Status::ok) return Status::invalid_argument;
  ByteReader r(f.data());
  HelloAckMsg v;
  v.protocol_version = r.u8();
  v.particles = r.u32();
  v.obs_samples = r.u32();
  v.depth = r.u32();
  v.workspace_bytes = r.u32();
  if (f.length > kHelloAckBaseSize) {
    get_name(r, v.application);
    get_name(r, v.profile);
  }
  if (finish(r) != Status::ok) return Status::invalid_argument;
  m = v;
  return Status::ok;
}

std::size_t encode(const TickMsg& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u32(m.step);
  w.u64(m.time_us);
  w.boolean(m.has_reading);
  w.u64(m.reading.timestamp_us);
  w.boolean(m.reading.valid);
  if (m.reading.size > kMaxReadingBytes) return 0;
  w.u8(m.reading.size);
  for (std::size_t i = 0; i < m.reading.size; ++i) w.u8(m.reading.bytes[i]);
  return finish(w);
}
Status decode(const Frame& f, TickMsg& m) {
  if (check(f, MessageType::tick) != Status::ok) return Status::invalid_argument;
  ByteReader r(f.data());
  TickMsg v;
  v.step = r.u32();
  v.time_us = r.u64();
  v.has_reading = r.boolean();
  v.reading.timestamp_us = r.u64();
  v.reading.valid = r.boolean();
  v.reading.size = r.u8();
  if (v.reading.size > kMaxReadingBytes) r.fail();
  for (std::size_t i = 0; r.ok() && i < v.reading.size; ++i) v.reading.bytes[i] = r.u8();
  if (finish(r) != Status::ok) return Status::invalid_argument;
  m = v;
  return Status::ok;
}

std::size_t encode(const CommandMsg& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u32(m.step);
  w.boolean(m.acted);
  w.u32(m.action);
  return finish(w);
}
Status decode(const Frame& f, CommandMsg& m) {
  if (check(f, MessageType::command) != Status::ok) return Status::invalid_argument;
  ByteReader r(f.data());
  CommandMsg v;
  v.step = r.u32();
  v.acted = r.boolean();
  v.action = r.u32();
  if (finish(r) != Status::ok) return Status::invalid_argument;
  m = v;
  return Status::ok;
}

std::size_t encode(const hal::StepRecord& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u32(m.step);
  w.u64(m.time_us);
  w.u8(static_cast<std::uint8_t>(m.mode));
  w.u32(m.action);
  w.boolean(m.acted);
  for (const double x : m.summary) w.f64(x);
  w.u32(m.readings_accepted);
  w.u32(m.readings_rejected);
  w.u8(static_cast<std::uint8_t>(m.plan_status));
  w.u64(m.plan_time_us);
  return finish(w);
}
Status decode(const Frame& f, hal::StepRecord& m) {
  if (check(f, MessageType::telemetry) != Status::ok) return Status::invalid_argument;
  ByteReader r(f.data());
  hal::StepRecord v;
  v.step = r.u32();
  v.time_us = r.u64();
  const std::uint8_t mode = r.u8();
  if (mode > static_cast<std::uint8_t>(hal::LoopMode::done)) r.fail();
  v.mode = static_cast<hal::LoopMode>(mode);
  v.action = r.u32();
  v.acted = r.boolean();
  for (double& x : v.summary) x = r.f64();
  v.readings_accepted = r.u32();
  v.readings_rejected = r.u32();
  const std::uint8_t status = r.u8();
  if (status > static_cast<std::uint8_t>(Status::numerical_failure)) r.fail();
  v.plan_status = static_cast<Status>(status);
  v.plan_time_us = r.u64();
  if (finish(r) != Status::ok) return Status::invalid_argument;
  m = v;
  return Status::ok;
}

LogMsg make_log(hal::LogLevel level, const char* text) {
  LogMsg m;
  m.level = level;
  std::size_t i = 0;
  for (; text != nullptr && text[i] != '\0' && i < kMaxLogText; ++i) m.text[i] = text[i];
  m.text[i] = '\0';
  return m;
}

// Log payload: level, then the characters (no NUL; the length says how many).
std::size_t encode(const LogMsg& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u8(static_cast<std::uint8_t>(m.level));
  for (std::size_t i = 0; i < kMaxLogText && m.text[i] != '\0'; ++i) w.u8(static_cast<std::uint8_t>(m.text[i]));
  return finish(w);
}
Status decode(const Frame& f, LogMsg& m) {
  if (check(f, MessageType::log) != Status::ok || f.length < 1 || f.length > 1 + kMaxLogText) {
    return Status::invalid_argument;
  }
  const std::uint8_t level = f.payload[0];
  if (level > static_cast<std::uint8_t>(hal::LogLevel::error)) return Status::invalid_argument;
  LogMsg v;
  v.level = static_cast<hal::LogLevel>(level);
  for (std::size_t i = 1; i < f.length; ++i) {
    const char c = static_cast<char>(f.payload[i]);
    if (c == '\0') return Status::invalid_argument;
    v.text[i - 1] = c;
  }
  v.text[f.length - 1] = '\0';
  m = v;
  return Status::ok;
}

std::size_t encode_shutdown(std::uint16_t sequence, std::span<std::uint8_t> out) {
  return encode_frame(static_cast<std::uint8_t>(MessageType::shutdown), sequence, {}, out);
}

}  // namespace sextant::link
