#pragma once
// The drive: carries out one of the mission's discrete actions (Experiment 3:
// 0 +x, 1 +y, 2 -x, 3 -y, one unit each), or holds the robot still.
#include <cstdint>

#include "sextant/base/status.hpp"

namespace sextant::hal {

class Drive {
 public:
  virtual ~Drive() = default;
  // Starts action `action` (0-based). invalid_argument if the board has no such action.
  [[nodiscard]] virtual Status apply(std::uint32_t action) = 0;
  // Stops and stays put (used when the robot no longer knows where it is).
  virtual void hold() = 0;
};

}  // namespace sextant::hal
