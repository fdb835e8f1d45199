#pragma once
// The simulated world of the beacon mission: the ground truth, kept apart from
// what the robot believes (ArduPilot SITL style). It moves the true position
// by the motion model, produces the beacon reading from the truth with the
// scenario's noise law, and detects collisions and reaching the goal. Its
// random numbers come from (seed, Purpose::world), independent of the planner's.
#include <cstdint>

#include "sextant/beacon/beacon_model.hpp"
#include "sextant/beacon/scenario.hpp"

namespace sextant::beacon::host {

struct WorldStep {
  beacon::Point2 position;  // the true position after the action
  beacon::Point2 reading;   // the sensor's reading there
  double reward = 0.0;      // R(x, a) of the position the action started from
  bool collided = false;    // the new position lies inside an obstacle
  bool at_goal = false;     // within goal_radius of the goal
};

class BeaconWorld {
 public:
  BeaconWorld(const beacon::Scenario& mission, std::uint64_t seed);

  // Applies action a to the truth. Panics (SEXTANT_CHECK) on an action index out of range.
  WorldStep apply(int action);

  const beacon::Point2& position() const { return position_; }
  bool at_goal() const;
  int steps() const { return step_; }

 private:
  const beacon::Scenario* mission_;
  beacon::BeaconModel model_;
  std::uint64_t seed_;
  beacon::Point2 position_;
  int step_ = 0;
};

}  // namespace sextant::beacon::host
