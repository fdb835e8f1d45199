#pragma once
// The parts of a firmware profile (firmware/profile.hpp) that every model on
// the generic model adapter shares: the adapter over the model, what an image
// holds (the model and the adapter), the adaptive planner on capacities P, a
// filter as large as P's particles, and the profile's name. An application
// derives its profile from it and adds its settings:
//
//   struct McuFirmware : firmware::AdaptiveModelFirmware<Model, StartDraw, sparse::McuProfile> {
//     static constexpr firmware::MissionConfig config() { ... }
//   };
//
// and may hide kMaxFilterParticles with a larger filter of its own.
#include <cstddef>

#include "sextant/firmware/model_adapter.hpp"
#include "sextant/firmware/profile.hpp"
#include "sextant/model/generative_model.hpp"
#include "sextant/sparse/adaptive_planner.hpp"

namespace sextant::firmware {

// InitialState: as for ModelAdapter, and default-constructible.
template <model::GenerativeModel M, typename InitialState, typename P>
struct AdaptiveModelFirmware {
  using Adapter = ModelAdapter<M, InitialState>;
  struct Image {
    M model{};
    Adapter adapter{model, InitialState{}};
  };
  using Profile = P;
  using Planner = sparse::AdaptiveSparsePlanner<M, P>;
  static constexpr std::size_t kMaxFilterParticles = firmware::kMaxFilterParticles<P>;
  static constexpr const char* kName = "mcu";
};

}  // namespace sextant::firmware
