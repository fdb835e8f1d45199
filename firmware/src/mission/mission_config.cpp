#include "sextant/firmware/mission_config.hpp"

#include <cmath>

namespace sextant::firmware {

Status validate(const MissionConfig& c) {
  const GateConfig& g = c.gate;
  if (!(g.max_abs_measurement > 0.0) || !std::isfinite(g.max_abs_measurement)) return Status::invalid_argument;
  if (!(g.innovation_chi2 > 0.0) || !(g.holding_innovation_chi2 >= g.innovation_chi2)) return Status::invalid_argument;
  if (g.max_age_us == 0 || c.sensor_timeout_us == 0 || c.plan_budget_us == 0) return Status::invalid_argument;
  if (c.filter_particles < 1) return Status::invalid_argument;
  return Status::ok;
}

}  // namespace sextant::firmware
