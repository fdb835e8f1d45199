#pragma once
// The reading gate: decides whether a beacon reading may update the filter.
// It rejects what the sensor itself flags, non-finite values, values outside
// the physical range, unknown beacons, delayed or out-of-order readings,
// stuck sensors (the same bit pattern twice: a noisy sensor never repeats
// itself exactly) and innovation outliers (the reading far from what the
// belief predicts, measured by the normalised innovation squared).
#include <array>
#include <cstdint>

#include "sextant/base/status.hpp"
#include "sextant/beacon/reading.hpp"
#include "sextant/hal/sensor.hpp"

namespace sextant::beacon {

struct GateConfig {
  // A reading whose coordinates exceed this (metres) cannot be physical.
  double max_abs_measurement = 100.0;
  // Reject when the normalised innovation squared nu' S^-1 nu exceeds this
  // (chi-square, 2 degrees of freedom: P(> 16) = 3.4e-4 for a consistent filter).
  double innovation_chi2 = 16.0;
  // While holding after a sensor loss the belief may lag: accept more.
  double holding_innovation_chi2 = 64.0;
  // Readings older than this when they arrive are stale (delayed); newer than
  // the clock, or older than the last accepted one, are out of order.
  std::uint64_t max_age_us = 500'000;
};

// invalid_argument when a threshold is out of range (NaN, not positive, the
// holding gate narrower than the normal one, a zero age).
Status validate(const GateConfig& config);

using SensorReading = hal::Reading<BeaconReading>;

enum class GateVerdict : std::uint8_t {
  accepted = 0,
  flagged_invalid,  // the sensor's own validity flag was false
  not_finite,       // NaN or infinity
  out_of_range,     // |z| beyond the physical range
  unknown_beacon,   // beacon index beyond the mission's table
  stale,            // older than max_age, from the future, or older than the last accepted
  stuck,            // bit-identical to the previous reading
  outlier,          // innovation beyond the chi-square gate
};
inline constexpr int kNumVerdicts = 8;

const char* to_string(GateVerdict v);

// What the belief predicts for a reading of one beacon: the mean relative
// position and its covariance (particle spread plus sensor noise).
struct PredictedReading {
  std::array<double, 2> mean{};
  double cov[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
};

class ReadingGate {
 public:
  explicit ReadingGate(const GateConfig& config) : config_(config) {}

  // Structural checks that need no belief (flag, finiteness, range, beacon,
  // timing, stuck). Records the reading for the stuck check either way.
  GateVerdict screen(const SensorReading& r, std::uint32_t num_beacons, std::uint64_t now_us);
  // The innovation check against the prediction; `holding` widens the gate.
  GateVerdict innovation(const SensorReading& r, const PredictedReading& p, bool holding) const;
  // Call for each reading finally accepted (for the out-of-order check).
  void accepted(const SensorReading& r) {
    last_accepted_us_ = r.timestamp_us;
    has_accepted_ = true;
  }

  // Normalised innovation squared of the last innovation() call (for telemetry and tests).
  [[nodiscard]] double last_nis() const { return last_nis_; }

 private:
  GateConfig config_;
  std::array<std::uint64_t, 2> last_bits_{};
  bool has_previous_ = false;
  std::uint64_t last_accepted_us_ = 0;
  bool has_accepted_ = false;
  mutable double last_nis_ = 0.0;
};

}  // namespace sextant::beacon
