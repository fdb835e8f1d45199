#pragma once
// Mission upload over the link: the host sends a mission as the bytes of the
// application's mission codec, cut into chunks that each fit one frame; the
// firmware stages the chunks, then hands the whole to the application, which
// decodes and checks every field, and answers with one mission_ack.
//
// mission_chunk payload (host -> firmware), little-endian:
//   offset  size  field
//   0       1     format: the application's mission format version
//   1       2     upload: the host's number for this upload (chunks of one
//                 upload share it; a chunk of another number starts over)
//   3       1     index of this chunk, 0 .. count - 1, sent in order
//   4       1     count of chunks, ceil(total / kMissionChunkData)
//   5       2     total: bytes of the whole mission, 1 .. kMaxMissionBytes
//   7       2     CRC-16/CCITT-FALSE of the whole mission's bytes
//   9       n     the bytes at offset index * kMissionChunkData; n is
//                 kMissionChunkData except in the last chunk (the rest)
//
// mission_ack payload (firmware -> host):
//   0       2     upload: the number of the upload answered
//   2       1     result (MissionResult)
//   3       2     field: the application's field id (rejected_field), else 0
//   5       2     index: which element of an array field, else kNoIndex
//
// The messages name no application: the field id means something only to
// the application, whose table turns it into a name on the host.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "sextant/base/status.hpp"
#include "sextant/link/frame.hpp"
#include "sextant/link/messages.hpp"

namespace sextant::link {

inline constexpr std::size_t kMissionChunkHeader = 9;
inline constexpr std::size_t kMissionChunkData = kMaxPayload - kMissionChunkHeader;  // 87
// The largest mission an image stages (the beacon mission is at most 840 bytes).
inline constexpr std::size_t kMaxMissionBytes = 1024;
inline constexpr std::size_t kMaxMissionChunks = (kMaxMissionBytes + kMissionChunkData - 1) / kMissionChunkData;
inline constexpr std::uint16_t kNoIndex = 0xFFFFu;

struct MissionChunkMsg {
  std::uint8_t format = 0;
  std::uint16_t upload = 0;
  std::uint8_t index = 0;
  std::uint8_t count = 0;
  std::uint16_t total = 0;
  std::uint16_t crc = 0;
  std::array<std::uint8_t, kMissionChunkData> bytes{};
  std::uint8_t size = 0;  // bytes used
};

enum class MissionResult : std::uint8_t {
  accepted = 0,        // staged; flown from the next hello on
  rejected_field = 1,  // the application refused a field (field, index say which)
  bad_chunk = 2,       // a chunk out of order, of the wrong size or disagreeing with the others
  too_large = 3,       // total beyond kMaxMissionBytes
  bad_crc = 4,         // the assembled bytes do not match the upload's CRC
  not_supported = 5,   // this image's application takes no uploaded missions
};
inline constexpr std::uint8_t kNumMissionResults = 6;

const char* to_string(MissionResult r);

struct MissionAckMsg {
  std::uint16_t upload = 0;
  MissionResult result = MissionResult::accepted;
  std::uint16_t field = 0;
  std::uint16_t index = kNoIndex;
};

std::size_t encode(const MissionChunkMsg& m, std::span<std::uint8_t> out);
std::size_t encode(const MissionAckMsg& m, std::span<std::uint8_t> out);
Status decode(const Frame& f, MissionChunkMsg& m);
Status decode(const Frame& f, MissionAckMsg& m);

constexpr MessageType type_of(const MissionChunkMsg&) { return MessageType::mission_chunk; }
constexpr MessageType type_of(const MissionAckMsg&) { return MessageType::mission_ack; }

// How many chunks a mission of `total` bytes takes (0 if it cannot travel).
constexpr std::size_t mission_chunk_count(std::size_t total) {
  return total == 0 || total > kMaxMissionBytes ? 0 : (total + kMissionChunkData - 1) / kMissionChunkData;
}

// Chunk `index` of `mission` (which must be 1 .. kMaxMissionBytes long).
MissionChunkMsg mission_chunk(std::span<const std::uint8_t> mission, std::uint8_t format, std::uint16_t upload,
                              std::size_t index);

// The firmware's staging area: takes chunks in order and says when a whole
// mission has arrived intact. Nothing it holds is used until complete, so a
// broken upload changes nothing but the staging itself.
class MissionAssembler {
 public:
  enum class Progress : std::uint8_t { incomplete, complete, failed };

  // Takes one chunk. On failed, `why` says what went wrong and the staging
  // is emptied (the next upload starts with its chunk 0).
  Progress feed(const MissionChunkMsg& chunk, MissionResult& why);
  // The whole mission (valid after feed() returned complete).
  [[nodiscard]] std::span<const std::uint8_t> bytes() const { return {buffer_.data(), total_}; }
  [[nodiscard]] std::uint8_t format() const { return format_; }
  [[nodiscard]] std::uint16_t upload() const { return upload_; }
  void reset() { next_ = 0; }

 private:
  std::array<std::uint8_t, kMaxMissionBytes> buffer_{};
  std::size_t total_ = 0;
  std::size_t next_ = 0;  // the chunk expected next; 0: none staged
  std::uint8_t format_ = 0;
  std::uint8_t count_ = 0;
  std::uint16_t upload_ = 0;
  std::uint16_t crc_ = 0;
};

}  // namespace sextant::link
