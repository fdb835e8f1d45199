#pragma once
// The actuator: carries out one of the application's discrete actions (an
// index into the model's actions: a move, a turn, "open the door"), or holds
// still. What an index means physically is the board's business.
#include <cstdint>

#include "sextant/base/status.hpp"

namespace sextant::hal {

class Actuator {
 public:
  virtual ~Actuator() = default;
  // Starts action `action` (0-based). invalid_argument if the board has no such action.
  [[nodiscard]] virtual Status apply(std::uint32_t action) = 0;
  // Stops and stays put (used when the robot no longer knows where it is).
  virtual void hold() = 0;
};

}  // namespace sextant::hal
