#pragma once
// The random baseline: a uniformly random action at every step, whatever the
// belief. It has the planners' interface (plan(model, belief, params,
// deadline) -> Result), so every closed loop that runs a planner runs it too;
// the draw is a pure function of params.seed, which a replanning loop changes
// per step (sparse/replanning_loop.hpp).
#include <cstdint>

#include "sextant/base/deadline.hpp"
#include "sextant/base/random.hpp"
#include "sextant/model/generative_model.hpp"
#include "sextant/sparse/particle_belief.hpp"
#include "sextant/sparse/sparse_types.hpp"

namespace sextant::baseline {

template <model::GenerativeModel Model, typename Profile>
class RandomPolicy {
 public:
  using State = typename Model::State;
  using Result = sparse::SparseResult<Profile::kMaxActions>;
  static constexpr const char* kName = "random";

  // A new episode: nothing to forget.
  void reset() {}

  template <std::size_t M>
  Result plan(const Model& model, const sparse::ParticleBelief<State, M>& /*belief*/,
              const sparse::SparseParams& params, const Deadline& /*deadline*/) {
    Result r;
    r.num_actions = model.num_actions();
    if (r.num_actions < 1 || r.num_actions > Profile::kMaxActions) {
      r.status = Status::invalid_argument;
      r.outcome = Outcome::invalid;
      return r;
    }
    constexpr std::uint64_t kKey = 0x2A4D0Full;
    r.action = static_cast<int>(
        RandomStream(params.seed, kKey, Purpose::generic).below(0, static_cast<std::uint32_t>(r.num_actions)));
    r.bounds_valid = false;
    return r;
  }
};

}  // namespace sextant::baseline
