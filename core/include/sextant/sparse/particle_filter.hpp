#pragma once
// The robot's particle filter for the closed loop: after each action and real
// reading, move every particle by the motion model, reweight by the
// observation likelihood, normalise, and resample when the effective sample
// size falls below N/2. A reading that no particle can explain resets the
// weights to equal (the propagated cloud is kept) and is reported.
#include <cstdint>

#include "sextant/base/random.hpp"
#include "sextant/base/status.hpp"
#include "sextant/model/batch.hpp"
#include "sextant/sparse/particle_belief.hpp"

namespace sextant::sparse {

struct FilterReport {
  Status status = Status::ok;  // numerical_failure: every weight vanished and was reset
  bool resampled = false;
  double effective_sample_size = 0.0;  // after reweighting, before resampling
};

// `step` numbers the update so that successive updates use fresh draws.
template <model::GenerativeModel Model, std::size_t N>
FilterReport filter_update(const Model& model, ParticleBelief<typename Model::State, N>& belief, int action,
                           const typename Model::Observation& reading, std::uint64_t seed, std::uint32_t step) {
  const RandomStream motion(seed, child_key(0xF117E5ull, step, 0), Purpose::filter);
  const RandomStream resampling(seed, child_key(0xF117E5ull, step, 1), Purpose::filter);
  FilterReport report;
  for (std::size_t i = 0; i < belief.size(); ++i) {
    const typename Model::State next = model.step(belief.state(i), action, motion, static_cast<std::uint32_t>(i));
    belief.state(i) = next;
    belief.set_log_weight(i, belief.log_weight(i) + model.log_observation(reading, next, action));
  }
  report.status = belief.normalise();
  report.effective_sample_size = belief.effective_sample_size();
  report.resampled = belief.resample_if_degenerate(resampling, 0);
  return report;
}

}  // namespace sextant::sparse
