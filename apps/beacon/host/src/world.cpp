#include "sextant/beacon/host/world.hpp"

#include <cmath>

#include "sextant/base/panic.hpp"
#include "sextant/base/random.hpp"

namespace sextant::beacon::host {

BeaconWorld::BeaconWorld(const beacon::Scenario& mission, std::uint64_t seed)
    : mission_(&mission), model_(mission.model), seed_(seed), position_(mission.true_start) {}

bool BeaconWorld::at_goal() const {
  const double dx = position_.x - mission_->model.goal.x, dy = position_.y - mission_->model.goal.y;
  return std::sqrt(dx * dx + dy * dy) <= mission_->goal_radius;
}

WorldStep BeaconWorld::apply(int action) {
  SEXTANT_CHECK(action >= 0 && action < model_.num_actions());
  const auto step = static_cast<std::uint32_t>(step_);
  const RandomStream motion(seed_, child_key(0x3017Dull, step, 0), Purpose::world);
  const RandomStream sensor(seed_, child_key(0x3017Dull, step, 1), Purpose::world);
  WorldStep out;
  out.reward = model_.reward(position_, action);
  position_ = model_.step(position_, action, motion, 0);
  out.position = position_;
  out.reading = model_.sample_observation(position_, action, sensor, 0);
  out.collided = model_.in_obstacle(position_);
  out.at_goal = at_goal();
  ++step_;
  return out;
}

}  // namespace sextant::beacon::host
