// Compiles the header-only part of the precise beacon model under the
// embedded flags and holds its frontier value.
#include "sextant/precise_beacon/precise_beacon_model.hpp"

#include <cmath>

#include "sextant/model/knowledge.hpp"

namespace sextant::precise_beacon {

static_assert(model::HasTerminalValue<PreciseBeaconModel>);

int steps_to_goal(const State& x) {
  const double ay = x.y < 0.0 ? -x.y : x.y;
  double d = 0.0;
  if (x.x <= kWallEast) {
    // West of the wall or inside the gap: to the centre line, then east.
    d = (x.x < kWallWest ? ay : 0.0) + (kGoalWest - x.x);
  } else {
    d = (x.x < kGoalWest ? kGoalWest - x.x : 0.0) + (ay > kGoalHalfHeight ? ay - kGoalHalfHeight : 0.0);
  }
  if (!(d < static_cast<double>(kMaxRouteSteps))) return kMaxRouteSteps;  // also NaN
  const int k = static_cast<int>(std::ceil(d));  // ceil is exact in IEEE arithmetic
  return k < 1 ? 1 : k;
}

double PreciseBeaconModel::terminal_value(const State& x) const {
  if (x.status != kActive) return 0.0;
  const int k = steps_to_goal(x);
  // sum_{t=1}^{k-1} gamma^(t-1) * (-1) + gamma^(k-1) * 100, in a fixed order.
  double value = 0.0, g = 1.0;
  for (int t = 1; t < k; ++t) {
    value += g * kStepReward;
    g *= kDiscount;
  }
  return value + g * kGoalReward;
}

}  // namespace sextant::precise_beacon
