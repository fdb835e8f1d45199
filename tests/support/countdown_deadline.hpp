#pragma once
// A deadline that expires after `polls` reads: the same point of a planning
// session on every run and every target, where a clock would vary.
#include "sextant/base/deadline.hpp"

namespace sextant::test {

class CountdownDeadline final : public Deadline {
 public:
  explicit CountdownDeadline(int polls) : left_(polls) {}
  bool expired() const override { return left_-- <= 0; }

 private:
  mutable int left_;
};

}  // namespace sextant::test
