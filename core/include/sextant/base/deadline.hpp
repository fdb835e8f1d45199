#pragma once
// core/ knows no clock. A planner is handed a Deadline and asks it whether
// time is up; the board (hal::Clock) or a test implements it.

namespace sextant {

class Deadline {
 public:
  virtual ~Deadline() = default;
  [[nodiscard]] virtual bool expired() const = 0;
};

// Never expires: for planners run to completion.
class NoDeadline final : public Deadline {
 public:
  [[nodiscard]] bool expired() const override { return false; }
};

}  // namespace sextant
