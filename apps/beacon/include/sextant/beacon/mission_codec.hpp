#pragma once
// A beacon mission (beacon::Scenario) as the bytes of a link upload
// (link/mission_upload.hpp), and the firmware's check of every field against
// the limits table (mission_limits.hpp) and the image's capacities.
//
// Format 1, little-endian, doubles as IEEE-754 bits (docs/beacon-mission.md):
//   u8 beacons, then per beacon f64 x, f64 y
//   u8 obstacles, then per obstacle f64 cx, f64 cy, f64 radius, f64 penalty
//   f64 goal x, y; f64 reward_scale; f64 epsilon; f64 motion_noise_var;
//   u8 noise law (0 grows-with-distance, 1 paper-literal, 2 constant); f64 base_var
//   u8 actions, then per action f64 dx, f64 dy
//   f64 discount; f64 initial mean x, y; f64 cov[0][0], [0][1], [1][0], [1][1];
//   f64 true start x, y; u32 steps; f64 goal_radius
#include <cstddef>
#include <cstdint>
#include <span>

#include "sextant/beacon/mission_limits.hpp"
#include "sextant/beacon/scenario.hpp"
#include "sextant/firmware/mission_adapter.hpp"
#include "sextant/link/mission_upload.hpp"

namespace sextant::beacon {

inline constexpr std::uint8_t kMissionFormat = 1;
// The longest mission: every array at the table's count.
inline constexpr std::size_t kMaxMissionBytes = 1 + 16 * kMaxBeacons + 1 + 32 * kMaxObstacles + 16 + 8 + 8 + 8 + 1 + 8 +
                                                1 + 16 * kMaxActions + 8 + 16 + 32 + 16 + 4 + 8;
static_assert(kMaxMissionBytes <= link::kMaxMissionBytes, "a beacon mission must fit the link's staging");

// The bytes written (0 when `out` is too small).
std::size_t encode_mission(const Scenario& mission, std::span<std::uint8_t> out);

// Decodes `bytes` of `format` into `out` and checks every field: the format,
// the counts against the table and `capacity`, each value against its
// range, the covariance positive definite; the first field refused is named
// (and the element's index for a beacon, obstacle or action). `out` is
// written only when every check passed.
firmware::MissionCheck decode_mission(std::uint8_t format, std::span<const std::uint8_t> bytes,
                                      const MissionCapacity& capacity, Scenario& out);

// The counts of `mission` against `capacity`: the first that does not fit
// (beacons, obstacles, actions), or none.
MissionField over_capacity(const Scenario& mission, const MissionCapacity& capacity);

}  // namespace sextant::beacon
