#pragma once
// The paper's bounds figure: the root's ub and lb of every action against
// the iteration of the adaptive planner (solid ub, dashed lb, one colour per
// action); a full planner's estimates appear as dotted reference lines.
#include <string>
#include <vector>

namespace sextant::report {

struct BoundsSeries {
  std::vector<std::vector<double>> ub;  // [iteration][action]
  std::vector<std::vector<double>> lb;
  std::vector<double> reference_q;  // optional: the full planner's estimates
};

std::string bounds_svg(const BoundsSeries& series, const std::string& title);

}  // namespace sextant::report
