#pragma once
// The paper's trajectory figure: obstacles (grey discs), the goal (star),
// beacons (triangles), the belief particles of every step (small dots, one
// colour per step) and the true path (blue dots and line).
#include <string>
#include <vector>

#include "sextant/beacon/scenario.hpp"

namespace sextant::beacon::host {

struct TrajectoryStep {
  beacon::Point2 truth;                   // true position at the start of the step
  std::vector<beacon::Point2> particles;  // the belief planned from
};

// `final_truth`: the true position after the last action.
std::string trajectory_svg(const beacon::Scenario& mission, const std::vector<TrajectoryStep>& steps,
                           const beacon::Point2& final_truth, const std::string& title);

}  // namespace sextant::beacon::host
