#pragma once
// The robot's particle filter, for every closed loop (the firmware's mission
// loop and the host's replanning loop): after an action, move every particle
// by the model's transition (predict); after a reading, reweight by the
// observation likelihood and normalise (reweight); then resample when the
// effective sample size falls below N/2 (resample). A reading that no
// particle can explain resets the weights to equal (the propagated cloud is
// kept) and is reported. The caller names the random streams, so that each
// loop keeps its own reproducible draws.
#include <cstdint>

#include "sextant/base/random.hpp"
#include "sextant/base/status.hpp"
#include "sextant/model/generative_model.hpp"
#include "sextant/sparse/particle_belief.hpp"

namespace sextant::sparse {

// Particle i moves by draw i of `motion`.
template <model::GenerativeModel Model, std::size_t N>
void filter_predict(const Model& model, ParticleBelief<typename Model::State, N>& belief, int action,
                    const RandomStream& motion) {
  for (std::size_t i = 0; i < belief.size(); ++i) {
    belief.state(i) = model.step(belief.state(i), action, motion, static_cast<std::uint32_t>(i));
  }
}

// Adds log O(z | x_i, a) to every weight and normalises. numerical_failure:
// every weight vanished and they were reset to equal.
template <model::GenerativeModel Model, std::size_t N>
Status filter_reweight(const Model& model, ParticleBelief<typename Model::State, N>& belief,
                       const typename Model::Observation& reading, int action) {
  for (std::size_t i = 0; i < belief.size(); ++i) {
    belief.set_log_weight(i, belief.log_weight(i) + model.log_observation(reading, belief.state(i), action));
  }
  return belief.normalise();
}

// Resamples (systematic, draw 0 of `resampling`) when the effective sample
// size is below N/2; true when it did.
template <typename State, std::size_t N>
bool filter_resample(ParticleBelief<State, N>& belief, const RandomStream& resampling) {
  return belief.resample_if_degenerate(resampling, 0);
}

struct FilterReport {
  Status status = Status::ok;  // numerical_failure: every weight vanished and was reset
  bool resampled = false;
  double effective_sample_size = 0.0;  // after reweighting, before resampling
};

// Predict, reweight and resample in one call, with the streams of update
// number `step` of `seed`.
template <model::GenerativeModel Model, std::size_t N>
FilterReport filter_update(const Model& model, ParticleBelief<typename Model::State, N>& belief, int action,
                           const typename Model::Observation& reading, std::uint64_t seed, std::uint32_t step) {
  constexpr std::uint64_t kKey = 0xF117E5ull;
  FilterReport report;
  filter_predict(model, belief, action, RandomStream(seed, child_key(kKey, step, 0), Purpose::filter));
  report.status = filter_reweight(model, belief, reading, action);
  report.effective_sample_size = belief.effective_sample_size();
  report.resampled = filter_resample(belief, RandomStream(seed, child_key(kKey, step, 1), Purpose::filter));
  return report;
}

}  // namespace sextant::sparse
