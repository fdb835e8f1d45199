#include "sextant/firmware/mission_config.hpp"

namespace sextant::firmware {

Status validate(const MissionConfig& c) {
  if (c.sensor_timeout_us == 0 || c.plan_budget_us == 0) return Status::invalid_argument;
  if (c.filter_particles < 1) return Status::invalid_argument;
  return Status::ok;
}

}  // namespace sextant::firmware
