// Compiles the header-only part of the precise beacon model under the
// embedded flags and holds its frontier value.
#include "sextant/precise_beacon/precise_beacon_model.hpp"

#include "sextant/model/knowledge.hpp"
#include "sextant/precise_beacon/firmware_profiles.hpp"

namespace sextant::precise_beacon {

static_assert(model::HasTerminalValue<PreciseBeaconModel>);

double PreciseBeaconModel::terminal_value(const State& x) const {
  if (x.status != kActive) return 0.0;
  // sum over t >= 1 of gamma^(t-1) R(x_t) along the east rollout, in a fixed order.
  const double ay = x.y < 0.0 ? -x.y : x.y;
  const bool fits = ay < kGapHalfWidth - kRolloutMargin;
  double value = 0.0, g = 1.0, at = x.x;
  for (int t = 1; t <= kMaxRolloutSteps; ++t) {
    const double next = at + 1.0;
    if (next >= kWallWest && at <= kWallEast && !fits) return value + g * kCollisionReward;
    if (in_goal(next, x.y)) return value + g * kGoalReward;
    value += g * kStepReward;
    g *= kDiscount;
    at = next;
  }
  return value;
}

}  // namespace sextant::precise_beacon
