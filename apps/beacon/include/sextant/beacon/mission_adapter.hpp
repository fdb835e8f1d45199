#pragma once
// The beacon application on the firmware's mission loop: the beacon model,
// its sensor's readings, the reading gate (flag, NaN/inf, range, beacon,
// timing, stuck, innovation), the goal test (the estimate within half the
// goal radius, tightly) and the telemetry summary (mean x, mean y, spread).
#include <array>
#include <cmath>
#include <cstdint>
#include <span>

#include "sextant/beacon/beacon_model.hpp"
#include "sextant/beacon/mission_codec.hpp"
#include "sextant/beacon/mission_limits.hpp"
#include "sextant/beacon/reading.hpp"
#include "sextant/beacon/reading_gate.hpp"
#include "sextant/beacon/scenario.hpp"
#include "sextant/firmware/mission_adapter.hpp"
#include "sextant/hal/telemetry.hpp"
#include "sextant/sparse/particle_belief.hpp"

namespace sextant::beacon {

class MissionAdapter {
 public:
  using Model = BeaconModel;
  using Reading = BeaconReading;
  static constexpr int kNumVerdicts = beacon::kNumVerdicts;
  // A scenario holds at most this many actions (checked against each profile).
  static constexpr int kMaxActions = static_cast<int>(beacon::kMaxActions);

  // Missions uploaded over the link (mission_codec.hpp).
  using Mission = Scenario;
  using MissionCapacity = beacon::MissionCapacity;

  // `scenario` must outlive the adapter.
  explicit MissionAdapter(const Scenario& scenario, const GateConfig& gate = GateConfig{})
      : scenario_(&scenario), model_(scenario.model), gate_config_(gate), gate_(gate) {}

  [[nodiscard]] const Model& model() const { return model_; }
  [[nodiscard]] const Scenario& scenario() const { return *scenario_; }
  [[nodiscard]] Status validate() const {
    return beacon::validate(*scenario_) == Status::ok && beacon::validate(gate_config_) == Status::ok
               ? Status::ok
               : Status::invalid_argument;
  }
  void reset() { gate_ = ReadingGate(gate_config_); }

  template <std::size_t N>
  Status sample_initial_belief(std::size_t n, std::uint64_t seed, sparse::ParticleBelief<Point2, N>& belief) const {
    return beacon::sample_initial_belief(*scenario_, n, seed, belief);
  }

  template <std::size_t N>
  std::uint8_t gate(const SensorReading& r, const sparse::ParticleBelief<Point2, N>& predicted, std::uint64_t now_us,
                    bool holding) {
    GateVerdict v = gate_.screen(r, static_cast<std::uint32_t>(model_.params().beacons.size()), now_us);
    if (v == GateVerdict::accepted) v = gate_.innovation(r, predict_reading(predicted, r.value.beacon), holding);
    if (v == GateVerdict::accepted) gate_.accepted(r);
    return static_cast<std::uint8_t>(v);
  }

  [[nodiscard]] Point2 observation(const Reading& r) const { return {r.measurement[0], r.measurement[1]}; }

  template <std::size_t N>
  [[nodiscard]] bool done(const sparse::ParticleBelief<Point2, N>& belief) const {
    const Point2 m = mean(belief);
    const double dx = m.x - model_.params().goal.x, dy = m.y - model_.params().goal.y;
    const double half = 0.5 * scenario_->goal_radius;
    return dx * dx + dy * dy <= half * half && spread(belief, m) <= half;
  }

  template <std::size_t N>
  [[nodiscard]] std::array<double, hal::kSummarySize> summary(const sparse::ParticleBelief<Point2, N>& belief) const {
    const Point2 m = mean(belief);
    return {m.x, m.y, spread(belief, m), 0.0};
  }

  static const char* verdict_name(std::uint8_t v) {
    return v < kNumVerdicts ? to_string(static_cast<GateVerdict>(v)) : "unknown";
  }

  // The link codec of the reading (firmware::LinkSensor).
  static bool decode_reading(std::span<const std::uint8_t> in, Reading& out) { return beacon::decode_reading(in, out); }
  static std::size_t encode_reading(const Reading& r, std::span<std::uint8_t> out) {
    return beacon::encode_reading(r, out);
  }

  static firmware::MissionCheck decode_mission(std::uint8_t format, std::span<const std::uint8_t> bytes,
                                               const MissionCapacity& capacity, Mission& out) {
    return beacon::decode_mission(format, bytes, capacity, out);
  }
  // Flies `mission` from the next start on (it must outlive the adapter's use of it).
  void use_mission(const Mission& mission) {
    scenario_ = &mission;
    model_ = BeaconModel(mission.model);
  }

  // The filter's weighted mean position and RMS distance from it.
  template <std::size_t N>
  static Point2 mean(const sparse::ParticleBelief<Point2, N>& belief) {
    Point2 m;
    for (std::size_t i = 0; i < belief.size(); ++i) {
      m.x += belief.weight(i) * belief.state(i).x;
      m.y += belief.weight(i) * belief.state(i).y;
    }
    return m;
  }
  template <std::size_t N>
  static double spread(const sparse::ParticleBelief<Point2, N>& belief, const Point2& m) {
    double s = 0.0;
    for (std::size_t i = 0; i < belief.size(); ++i) {
      const double dx = belief.state(i).x - m.x, dy = belief.state(i).y - m.y;
      s += belief.weight(i) * (dx * dx + dy * dy);
    }
    return std::sqrt(s);
  }

 private:
  // Mean and covariance of x - x_b over the particles, plus the sensor's
  // noise at the mean's distance from the beacon.
  template <std::size_t N>
  [[nodiscard]] PredictedReading predict_reading(const sparse::ParticleBelief<Point2, N>& belief,
                                                 std::uint32_t beacon_index) const {
    const Point2& b = model_.params().beacons[beacon_index];
    const Point2 m = mean(belief);
    PredictedReading p;
    p.mean = {m.x - b.x, m.y - b.y};
    for (std::size_t i = 0; i < belief.size(); ++i) {
      const double w = belief.weight(i);
      const double dx = belief.state(i).x - m.x, dy = belief.state(i).y - m.y;
      p.cov[0][0] += w * dx * dx;
      p.cov[0][1] += w * dx * dy;
      p.cov[1][1] += w * dy * dy;
    }
    const double var = model_.observation_variance(std::sqrt(p.mean[0] * p.mean[0] + p.mean[1] * p.mean[1]));
    p.cov[0][0] += var;
    p.cov[1][1] += var;
    p.cov[1][0] = p.cov[0][1];
    return p;
  }

  const Scenario* scenario_;
  BeaconModel model_;
  GateConfig gate_config_;
  ReadingGate gate_;
};

static_assert(firmware::MissionAdapter<MissionAdapter>);

}  // namespace sextant::beacon
