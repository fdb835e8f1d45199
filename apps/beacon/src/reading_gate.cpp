#include "sextant/beacon/reading_gate.hpp"

#include <bit>
#include <cmath>

namespace sextant::beacon {

Status validate(const GateConfig& g) {
  if (!(g.max_abs_measurement > 0.0) || !std::isfinite(g.max_abs_measurement)) return Status::invalid_argument;
  if (!(g.innovation_chi2 > 0.0) || !(g.holding_innovation_chi2 >= g.innovation_chi2)) return Status::invalid_argument;
  if (g.max_age_us == 0) return Status::invalid_argument;
  return Status::ok;
}

const char* to_string(GateVerdict v) {
  switch (v) {
    case GateVerdict::accepted: return "accepted";
    case GateVerdict::flagged_invalid: return "flagged_invalid";
    case GateVerdict::not_finite: return "not_finite";
    case GateVerdict::out_of_range: return "out_of_range";
    case GateVerdict::unknown_beacon: return "unknown_beacon";
    case GateVerdict::stale: return "stale";
    case GateVerdict::stuck: return "stuck";
    case GateVerdict::outlier: return "outlier";
  }
  return "unknown";
}

GateVerdict ReadingGate::screen(const SensorReading& r, std::uint32_t num_beacons, std::uint64_t now_us) {
  const std::array<std::uint64_t, 2> bits = {std::bit_cast<std::uint64_t>(r.value.measurement[0]),
                                             std::bit_cast<std::uint64_t>(r.value.measurement[1])};
  const bool repeated = has_previous_ && bits == last_bits_;
  last_bits_ = bits;
  has_previous_ = true;

  if (!r.valid) return GateVerdict::flagged_invalid;
  if (!std::isfinite(r.value.measurement[0]) || !std::isfinite(r.value.measurement[1])) return GateVerdict::not_finite;
  if (std::fabs(r.value.measurement[0]) > config_.max_abs_measurement ||
      std::fabs(r.value.measurement[1]) > config_.max_abs_measurement) {
    return GateVerdict::out_of_range;
  }
  if (r.value.beacon >= num_beacons) return GateVerdict::unknown_beacon;
  if (r.timestamp_us > now_us || now_us - r.timestamp_us > config_.max_age_us ||
      (has_accepted_ && r.timestamp_us <= last_accepted_us_)) {
    return GateVerdict::stale;
  }
  if (repeated) return GateVerdict::stuck;
  return GateVerdict::accepted;
}

GateVerdict ReadingGate::innovation(const SensorReading& r, const PredictedReading& p, bool holding) const {
  const double nx = r.value.measurement[0] - p.mean[0];
  const double ny = r.value.measurement[1] - p.mean[1];
  const double a = p.cov[0][0], b = p.cov[0][1], c = p.cov[1][1];
  const double det = a * c - b * b;
  if (!(det > 0.0) || !std::isfinite(det)) {
    last_nis_ = INFINITY;
    return GateVerdict::outlier;
  }
  // nu' S^-1 nu with S^-1 = [c -b; -b a] / det.
  last_nis_ = (c * nx * nx - 2.0 * b * nx * ny + a * ny * ny) / det;
  const double limit = holding ? config_.holding_innovation_chi2 : config_.innovation_chi2;
  return last_nis_ <= limit ? GateVerdict::accepted : GateVerdict::outlier;
}

}  // namespace sextant::beacon
