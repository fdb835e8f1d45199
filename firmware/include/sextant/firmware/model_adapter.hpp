#pragma once
// The mission adapter for a model that needs nothing more (firmware/
// mission_adapter.hpp lists what an adapter decides): the sensor delivers the
// model's own Observation, every reading the sensor does not flag passes, the
// mission never declares itself done, and the telemetry summary is empty. The
// application supplies only the initial belief, as a function of a random
// stream and a particle index. A problem starts here and writes its own
// adapter once it has a gate (physical ranges, timing) or a goal test.
#include <array>
#include <cstdint>
#include <cstring>
#include <span>

#include "sextant/base/random.hpp"
#include "sextant/base/status.hpp"
#include "sextant/firmware/mission_adapter.hpp"
#include "sextant/hal/sensor.hpp"
#include "sextant/hal/telemetry.hpp"
#include "sextant/model/generative_model.hpp"
#include "sextant/sparse/particle_belief.hpp"

namespace sextant::firmware {

// InitialState: a callable (const RandomStream&, std::uint32_t i) -> State,
// particle i of the initial belief from draw i of the stream.
template <model::GenerativeModel M, typename InitialState>
class ModelAdapter {
 public:
  using Model = M;
  using Reading = typename M::Observation;
  static constexpr int kNumVerdicts = 2;  // 0 accepted, 1 flagged invalid by the sensor

  // `model` must outlive the adapter.
  ModelAdapter(const M& model, InitialState initial) : model_(&model), initial_(initial) {}

  [[nodiscard]] const Model& model() const { return *model_; }
  [[nodiscard]] Status validate() const { return model_->num_actions() >= 1 ? Status::ok : Status::invalid_argument; }
  void reset() {}

  template <std::size_t N>
  Status sample_initial_belief(std::size_t n, std::uint64_t seed,
                               sparse::ParticleBelief<typename M::State, N>& belief) const {
    if (n == 0 || n > N) return Status::invalid_argument;
    const RandomStream stream(seed, kInitialKey, Purpose::filter);
    return belief.assign_drawn(n, [&](std::size_t i) { return initial_(stream, static_cast<std::uint32_t>(i)); });
  }

  template <typename Belief>
  std::uint8_t gate(const hal::Reading<Reading>& r, const Belief&, std::uint64_t, bool) {
    return r.valid ? 0 : 1;
  }
  [[nodiscard]] typename M::Observation observation(const Reading& r) const { return r; }
  template <typename Belief>
  [[nodiscard]] bool done(const Belief&) const {
    return false;
  }
  template <typename Belief>
  [[nodiscard]] std::array<double, hal::kSummarySize> summary(const Belief&) const {
    return {};
  }
  static const char* verdict_name(std::uint8_t v) { return v == 0 ? "accepted" : "flagged_invalid"; }

  // The link codec: the observation's bytes as they are in memory. Correct
  // between targets of one byte order (every target here is little-endian);
  // an application with another sensor writes its own codec.
  static bool decode_reading(std::span<const std::uint8_t> in, Reading& out) {
    if (in.size() != sizeof(Reading)) return false;
    std::memcpy(&out, in.data(), sizeof(Reading));
    return true;
  }
  static std::size_t encode_reading(const Reading& r, std::span<std::uint8_t> out) {
    if (out.size() < sizeof(Reading)) return 0;
    std::memcpy(out.data(), &r, sizeof(Reading));
    return sizeof(Reading);
  }

 private:
  static constexpr std::uint64_t kInitialKey = 0x1417ull;

  const M* model_;
  InitialState initial_;
};

}  // namespace sextant::firmware
