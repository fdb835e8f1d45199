#pragma once
// The limits of every field of a beacon mission, in one table: the scenario
// file reader (apps/beacon/host, scenario_file.cpp) and the firmware's check
// of an uploaded mission (mission_codec.hpp) both read their ranges here, so
// a scenario the host accepts is a mission the firmware accepts, and a field
// either refuses is named the same way (docs/beacon-mission.md lists them).
// Plain constants, no heap: the images use it.
#include <cstddef>
#include <cstdint>

#include "sextant/beacon/beacon_model.hpp"

namespace sextant::beacon {

// Coordinates beyond this are surely a mistake (and would lose precision).
inline constexpr double kMaxCoordinate = 1e6;
inline constexpr int kMaxSteps = 1000;

// The fields of a mission; the ids travel in the link's reject frame
// (link::MissionAckMsg::field), so existing values never change.
enum class MissionField : std::uint16_t {
  none = 0,
  format = 1,     // the mission format version of the upload
  size = 2,       // the upload's length: bytes missing or left over
  beacons = 3,    // the number of beacons
  beacon = 4,     // a beacon's position
  obstacles = 5,  // the number of obstacles
  obstacle_center = 6,
  obstacle_radius = 7,
  obstacle_penalty = 8,
  goal_position = 9,
  goal_reward_scale = 10,
  goal_epsilon = 11,
  motion_noise_var = 12,
  noise_law = 13,
  noise_base_var = 14,
  initial_mean = 15,
  initial_cov = 16,  // an entry out of range, or not symmetric positive definite
  true_start = 17,
  actions = 18,  // the number of actions
  action = 19,   // an action's displacement
  steps = 20,
  goal_radius = 21,
  discount = 22,
};
inline constexpr std::uint16_t kNumMissionFields = 23;

// One field's range: a number in [lo, hi], or (lo, hi] when lo_open. For a
// count (beacons, obstacles, actions) the range of the number of entries;
// for a point, the range of each coordinate; for steps, an integer range;
// for noise_law, the index of the law.
struct FieldLimit {
  MissionField field = MissionField::none;
  const char* name = "";  // the JSON path of scenario files; "[]" stands for the element's index
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  bool integer = false;
};

inline constexpr FieldLimit kMissionLimits[kNumMissionFields] = {
    {MissionField::none, "(none)", 0.0, 0.0, false, false},
    {MissionField::format, "(format)", 1.0, 1.0, false, true},
    {MissionField::size, "(size)", 0.0, 0.0, false, true},
    {MissionField::beacons, "beacons", 1.0, static_cast<double>(kMaxBeacons), false, true},
    {MissionField::beacon, "beacons[]", -kMaxCoordinate, kMaxCoordinate, false, false},
    {MissionField::obstacles, "obstacles", 0.0, static_cast<double>(kMaxObstacles), false, true},
    {MissionField::obstacle_center, "obstacles[].center", -kMaxCoordinate, kMaxCoordinate, false, false},
    {MissionField::obstacle_radius, "obstacles[].radius", 0.0, 1e6, true, false},
    {MissionField::obstacle_penalty, "obstacles[].penalty", 0.0, 1e9, false, false},
    {MissionField::goal_position, "goal.position", -kMaxCoordinate, kMaxCoordinate, false, false},
    {MissionField::goal_reward_scale, "goal.reward_scale", 0.0, 1e9, false, false},
    {MissionField::goal_epsilon, "goal.epsilon", 1e-9, 1e6, false, false},
    {MissionField::motion_noise_var, "motion_noise_var", 0.0, 100.0, true, false},
    {MissionField::noise_law, "observation_noise.law", 0.0, 2.0, false, true},
    {MissionField::noise_base_var, "observation_noise.base_var", 0.0, 100.0, true, false},
    {MissionField::initial_mean, "initial_belief.mean", -kMaxCoordinate, kMaxCoordinate, false, false},
    {MissionField::initial_cov, "initial_belief.cov", -1e6, 1e6, false, false},
    {MissionField::true_start, "true_start", -kMaxCoordinate, kMaxCoordinate, false, false},
    {MissionField::actions, "actions", 1.0, static_cast<double>(kMaxActions), false, true},
    {MissionField::action, "actions[]", -kMaxCoordinate, kMaxCoordinate, false, false},
    {MissionField::steps, "steps", 1.0, static_cast<double>(kMaxSteps), false, true},
    {MissionField::goal_radius, "goal_radius", 0.0, 1e6, true, false},
    {MissionField::discount, "discount", 0.0, 1.0, true, false},
};

constexpr bool table_in_order() {
  for (std::uint16_t i = 0; i < kNumMissionFields; ++i) {
    if (static_cast<std::uint16_t>(kMissionLimits[i].field) != i) return false;
  }
  return true;
}
static_assert(table_in_order(), "kMissionLimits: one row per MissionField, in the enum's order");

constexpr const FieldLimit& limit(MissionField f) { return kMissionLimits[static_cast<std::uint16_t>(f)]; }

// The field of a reject frame's id; none for an id the table does not have.
constexpr MissionField field_from_id(std::uint16_t id) {
  return id < kNumMissionFields ? static_cast<MissionField>(id) : MissionField::none;
}

// x within the field's range (false for NaN and infinities).
constexpr bool within(MissionField f, double x) {
  const FieldLimit& l = limit(f);
  return (l.lo_open ? x > l.lo : x >= l.lo) && x <= l.hi;
}

// How many beacons, obstacles and actions one firmware profile's image
// holds (firmware_profiles.hpp); at most the table's counts.
struct MissionCapacity {
  std::size_t beacons = kMaxBeacons;
  std::size_t obstacles = kMaxObstacles;
  std::size_t actions = kMaxActions;
};

constexpr bool fits_types(const MissionCapacity& c) {
  return c.beacons >= 1 && c.beacons <= kMaxBeacons && c.obstacles <= kMaxObstacles && c.actions >= 1 &&
         c.actions <= kMaxActions;
}

}  // namespace sextant::beacon
