#pragma once
// The reading gate: decides whether a beacon reading may update the filter.
// It rejects what the sensor itself flags, non-finite values, values outside
// the physical range, unknown beacons, delayed or out-of-order readings,
// stuck sensors (the same bit pattern twice: a noisy sensor never repeats
// itself exactly) and innovation outliers (the reading far from what the
// belief predicts, measured by the normalised innovation squared).
#include <array>
#include <cstdint>

#include "sextant/firmware/mission_config.hpp"
#include "sextant/hal/beacon_sensor.hpp"

namespace sextant::firmware {

enum class GateVerdict : std::uint8_t {
  accepted = 0,
  flagged_invalid,   // the sensor's own validity flag was false
  not_finite,        // NaN or infinity
  out_of_range,      // |z| beyond the physical range
  unknown_beacon,    // beacon index beyond the mission's table
  stale,             // older than max_age, from the future, or older than the last accepted
  stuck,             // bit-identical to the previous reading
  outlier,           // innovation beyond the chi-square gate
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
  GateVerdict screen(const hal::BeaconReading& r, std::uint32_t num_beacons, std::uint64_t now_us);
  // The innovation check against the prediction; `holding` widens the gate.
  GateVerdict innovation(const hal::BeaconReading& r, const PredictedReading& p, bool holding) const;
  // Call for each reading finally accepted (for the out-of-order check).
  void accepted(const hal::BeaconReading& r) {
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

}  // namespace sextant::firmware
