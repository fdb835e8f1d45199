#include "sextant/link/mission_upload.hpp"

#include <algorithm>

#include "sextant/link/crc16.hpp"
#include "sextant/link/wire.hpp"

namespace sextant::link {
namespace {

// The data bytes chunk `index` of a `total`-byte mission carries.
constexpr std::size_t chunk_size(std::size_t total, std::size_t index) {
  const std::size_t offset = index * kMissionChunkData;
  return offset >= total ? 0 : std::min(kMissionChunkData, total - offset);
}

}  // namespace

const char* to_string(MissionResult r) {
  switch (r) {
    case MissionResult::accepted: return "accepted";
    case MissionResult::rejected_field: return "rejected field";
    case MissionResult::bad_chunk: return "bad chunk";
    case MissionResult::too_large: return "too large";
    case MissionResult::bad_crc: return "bad CRC";
    case MissionResult::not_supported: return "not supported";
  }
  return "unknown";
}

std::size_t encode(const MissionChunkMsg& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u8(m.format);
  w.u16(m.upload);
  w.u8(m.index);
  w.u8(m.count);
  w.u16(m.total);
  w.u16(m.crc);
  if (m.size > kMissionChunkData) return 0;
  for (std::size_t i = 0; i < m.size; ++i) w.u8(m.bytes[i]);
  return w.ok() ? w.size() : 0;
}

Status decode(const Frame& f, MissionChunkMsg& m) {
  if (f.type != static_cast<std::uint8_t>(MessageType::mission_chunk) || f.length <= kMissionChunkHeader) {
    return Status::invalid_argument;
  }
  ByteReader r(f.data());
  MissionChunkMsg v;
  v.format = r.u8();
  v.upload = r.u16();
  v.index = r.u8();
  v.count = r.u8();
  v.total = r.u16();
  v.crc = r.u16();
  v.size = static_cast<std::uint8_t>(f.length - kMissionChunkHeader);
  for (std::size_t i = 0; i < v.size; ++i) v.bytes[i] = r.u8();
  if (!r.finished()) return Status::invalid_argument;
  m = v;
  return Status::ok;
}

std::size_t encode(const MissionAckMsg& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u16(m.upload);
  w.u8(static_cast<std::uint8_t>(m.result));
  w.u16(m.field);
  w.u16(m.index);
  return w.ok() ? w.size() : 0;
}

Status decode(const Frame& f, MissionAckMsg& m) {
  if (f.type != static_cast<std::uint8_t>(MessageType::mission_ack)) return Status::invalid_argument;
  ByteReader r(f.data());
  MissionAckMsg v;
  v.upload = r.u16();
  const std::uint8_t result = r.u8();
  if (result >= kNumMissionResults) r.fail();
  v.result = static_cast<MissionResult>(result);
  v.field = r.u16();
  v.index = r.u16();
  if (!r.finished()) return Status::invalid_argument;
  m = v;
  return Status::ok;
}

MissionChunkMsg mission_chunk(std::span<const std::uint8_t> mission, std::uint8_t format, std::uint16_t upload,
                              std::size_t index) {
  MissionChunkMsg c;
  c.format = format;
  c.upload = upload;
  c.index = static_cast<std::uint8_t>(index);
  c.count = static_cast<std::uint8_t>(mission_chunk_count(mission.size()));
  c.total = static_cast<std::uint16_t>(mission.size());
  c.crc = crc16(mission);
  c.size = static_cast<std::uint8_t>(chunk_size(mission.size(), index));
  std::copy_n(mission.begin() + static_cast<std::ptrdiff_t>(index * kMissionChunkData), c.size, c.bytes.begin());
  return c;
}

MissionAssembler::Progress MissionAssembler::feed(const MissionChunkMsg& chunk, MissionResult& why) {
  const auto fail = [&](MissionResult r) {
    next_ = 0;
    why = r;
    return Progress::failed;
  };
  if (chunk.index == 0) {
    // Chunk 0 starts an upload, whatever was staged before.
    if (chunk.total == 0 || chunk.total > kMaxMissionBytes) return fail(MissionResult::too_large);
    if (chunk.count != mission_chunk_count(chunk.total)) return fail(MissionResult::bad_chunk);
    total_ = chunk.total;
    count_ = chunk.count;
    format_ = chunk.format;
    upload_ = chunk.upload;
    crc_ = chunk.crc;
  } else if (next_ == 0 || chunk.index != next_ || chunk.upload != upload_ || chunk.total != total_ ||
             chunk.count != count_ || chunk.format != format_ || chunk.crc != crc_) {
    return fail(MissionResult::bad_chunk);
  }
  if (chunk.size != chunk_size(total_, chunk.index)) return fail(MissionResult::bad_chunk);
  std::copy_n(chunk.bytes.begin(), chunk.size,
              buffer_.begin() + static_cast<std::ptrdiff_t>(chunk.index * kMissionChunkData));
  next_ = static_cast<std::size_t>(chunk.index) + 1;
  if (next_ < count_) return Progress::incomplete;
  next_ = 0;
  if (crc16(bytes()) != crc_) {
    why = MissionResult::bad_crc;
    return Progress::failed;
  }
  why = MissionResult::accepted;
  return Progress::complete;
}

}  // namespace sextant::link
