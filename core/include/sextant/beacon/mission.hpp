#pragma once
// The closed-loop mission step (sense -> filter -> plan), in one place so
// that the firmware application can run it behind the HAL unchanged: each
// call takes the sensor reading that followed the previous action (none on
// the first step), updates the robot's particle belief, plans from it and
// returns the action to drive. Acting and sensing belong to the caller (the
// host simulator's world, or the board's drivers).
#include <cstdint>

#include "sextant/base/deadline.hpp"
#include "sextant/beacon/beacon_model.hpp"
#include "sextant/sparse/particle_filter.hpp"
#include "sextant/sparse/sparse_types.hpp"

namespace sextant::beacon {

template <typename Planner, std::size_t N>
class Mission {
 public:
  using Belief = sparse::ParticleBelief<Point2, N>;
  using PlanResult = typename Planner::Result;

  struct Step {
    int action = 0;
    PlanResult plan{};
    bool filtered = false;  // false on the first step (no reading yet)
    sparse::FilterReport filter{};
  };

  Mission(const BeaconModel& model, Planner& planner, const sparse::SparseParams& params, std::uint64_t seed)
      : model_(&model), planner_(&planner), params_(params), seed_(seed) {}

  void start(const Belief& initial) {
    belief_ = initial;
    step_ = 0;
    last_action_ = -1;
  }

  // One step. `reading` is the reading taken after the previous action.
  Step step(const Point2* reading, const Deadline& deadline = NoDeadline{}) {
    Step s;
    if (reading != nullptr && last_action_ >= 0) {
      s.filter = sparse::filter_update(*model_, belief_, last_action_, *reading, seed_,
                                       static_cast<std::uint32_t>(step_));
      s.filtered = true;
    }
    sparse::SparseParams p = params_;
    p.seed = mix64(seed_ ^ mix64(static_cast<std::uint64_t>(step_) + 0x5E55ull));
    s.plan = planner_->plan(*model_, belief_, p, deadline);
    s.action = s.plan.action;
    last_action_ = s.action;
    ++step_;
    return s;
  }

  const Belief& belief() const { return belief_; }
  int steps_taken() const { return step_; }

 private:
  const BeaconModel* model_;
  Planner* planner_;
  sparse::SparseParams params_;
  std::uint64_t seed_;
  Belief belief_{};
  int step_ = 0;
  int last_action_ = -1;
};

}  // namespace sextant::beacon
