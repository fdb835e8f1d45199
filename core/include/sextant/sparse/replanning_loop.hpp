#pragma once
// The replanning loop of the benchmarks (filter -> plan, for any model): each
// call takes the reading that followed the previous action (none on the
// first step), updates the particle belief, plans from it and returns the
// action. Acting and sensing belong to the caller. It has no HAL, no gate and
// no clock: the firmware's mission loop (firmware/mission_loop.hpp) is the
// one that runs on a robot; this one measures planners on a belief sequence.
#include <cstdint>

#include "sextant/base/deadline.hpp"
#include "sextant/model/generative_model.hpp"
#include "sextant/sparse/particle_filter.hpp"
#include "sextant/sparse/sparse_types.hpp"

namespace sextant::sparse {

template <model::GenerativeModel Model, typename Planner, std::size_t N>
class ReplanningLoop {
 public:
  using Belief = ParticleBelief<typename Model::State, N>;
  using PlanResult = typename Planner::Result;

  struct Step {
    int action = 0;
    PlanResult plan{};
    bool filtered = false;  // false on the first step (no reading yet)
    FilterReport filter{};
  };

  ReplanningLoop(const Model& model, Planner& planner, const SparseParams& params, std::uint64_t seed)
      : model_(&model), planner_(&planner), params_(params), seed_(seed) {}

  void start(const Belief& initial) {
    belief_ = initial;
    step_ = 0;
    last_action_ = -1;
  }

  // One step. `reading` is the reading taken after the previous action.
  Step step(const typename Model::Observation* reading, const Deadline& deadline = NoDeadline{}) {
    Step s;
    if (reading != nullptr && last_action_ >= 0) {
      s.filter = filter_update(*model_, belief_, last_action_, *reading, seed_, static_cast<std::uint32_t>(step_));
      s.filtered = true;
    }
    SparseParams p = params_;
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
  const Model* model_;
  Planner* planner_;
  SparseParams params_;
  std::uint64_t seed_;
  Belief belief_{};
  int step_ = 0;
  int last_action_ = -1;
};

}  // namespace sextant::sparse
