#pragma once
// The corridor door: a small model written against Sextant's model interface
// (sextant/model/generative_model.hpp), as a project outside the repository
// would write one.
//
// A robot stands in a corridor of kCells cells (0 .. kCells - 1) and does
// not know in which. One cell, kDoorCell, has the door it must go through.
// It may step left or right (cost 1; the step fails and the robot stays put
// 20% of the time; a step into the end wall stays put) or try the door
// (+20 when it stands at the door, -10 anywhere else). After trying the door
// the robot is put back at a uniformly random cell and the task starts again.
// After every action its door sensor reads the cell it ends in: "door" with
// probability 0.8 at the door and 0.1 anywhere else.
#include <cstdint>
#include <limits>

#include "sextant/base/random.hpp"
#include "sextant/model/generative_model.hpp"

namespace corridor {

inline constexpr int kCells = 8;
inline constexpr int kDoorCell = 5;

// Actions.
inline constexpr int kLeft = 0;
inline constexpr int kRight = 1;
inline constexpr int kEnter = 2;
inline constexpr int kNumActions = 3;

// Observations: what the door sensor reads.
inline constexpr int kSeeWall = 0;
inline constexpr int kSeeDoor = 1;

inline constexpr double kStepReward = -1.0;
inline constexpr double kDoorReward = 20.0;    // trying the door at the door
inline constexpr double kWrongReward = -10.0;  // trying the door elsewhere

// One transition's randomness is one integer in [0, kNoiseRange): whether a
// step fails (noise % 10 < 2: 20%) and where the robot is put back after
// trying the door (noise / 10). Drawn whatever the action, since the
// planners apply one noise per particle under every action.
inline constexpr std::uint32_t kNoiseRange = 10u * kCells;

inline constexpr const char* action_name(int a) {
  return a == kLeft ? "left" : a == kRight ? "right" : a == kEnter ? "enter" : "?";
}

class CorridorModel {
 public:
  using State = int;        // the cell the robot is in
  using Observation = int;  // kSeeWall or kSeeDoor
  using Noise = int;

  explicit constexpr CorridorModel(double discount = 0.95) : discount_(discount) {}

  constexpr int num_actions() const { return kNumActions; }
  constexpr double discount() const { return discount_; }

  // Integer arithmetic on the stream's bits only, so every target draws the
  // same noise.
  constexpr Noise draw_noise(const sextant::RandomStream& stream, std::uint32_t index) const {
    return static_cast<Noise>(stream.below(index, kNoiseRange));
  }

  constexpr State apply(State x, int a, Noise noise) const {
    if (a == kEnter) return noise / 10;
    if (noise % 10 < 2) return x;  // the step failed
    const int next = a == kLeft ? x - 1 : x + 1;
    return next < 0 ? 0 : next >= kCells ? kCells - 1 : next;
  }

  constexpr State step(State x, int a, const sextant::RandomStream& stream, std::uint32_t index) const {
    return apply(x, a, draw_noise(stream, index));
  }

  // The sensor reads the cell reached, whatever the action.
  constexpr Observation sample_observation(State x_next, int, const sextant::RandomStream& stream,
                                           std::uint32_t index) const {
    const double p_door = x_next == kDoorCell ? kHitRate : kFalseAlarmRate;
    return stream.uniform(index) < p_door ? kSeeDoor : kSeeWall;
  }

  // The logarithms are constants (the doubles nearest to log 0.8, log 0.2,
  // log 0.1 and log 0.9), so the particle weights do not depend on libm.
  constexpr double log_observation(Observation z, State x_next, int) const {
    if (z != kSeeWall && z != kSeeDoor) return -std::numeric_limits<double>::infinity();
    if (x_next == kDoorCell) return z == kSeeDoor ? kLogHit : kLogMiss;
    return z == kSeeDoor ? kLogFalseAlarm : kLogQuiet;
  }

  constexpr double reward(State x, int a) const {
    if (a != kEnter) return kStepReward;
    return x == kDoorCell ? kDoorReward : kWrongReward;
  }

  constexpr bool state_only_reward() const { return false; }
  constexpr double max_abs_reward() const { return kDoorReward; }

  static constexpr double kHitRate = 0.8;
  static constexpr double kFalseAlarmRate = 0.1;
  static constexpr double kLogHit = -0.2231435513142097;         // log 0.8
  static constexpr double kLogMiss = -1.6094379124341003;        // log 0.2
  static constexpr double kLogFalseAlarm = -2.3025850929940455;  // log 0.1
  static constexpr double kLogQuiet = -0.10536051565782628;      // log 0.9

 private:
  double discount_;
};

static_assert(sextant::model::GenerativeModel<CorridorModel>);

}  // namespace corridor
