#include "planning/sparse_planners.hpp"

namespace sextant::planning {

std::vector<std::string> sparse_planner_names() {
  std::vector<std::string> names;
  names.reserve(sparse::kPlanners.size());
  for (const sparse::PlannerInfo& p : sparse::kPlanners) names.emplace_back(p.name);
  return names;
}

std::string sparse_planner_list() {
  std::string names;
  for (const std::string& n : sparse_planner_names()) names += (names.empty() ? "" : ", ") + n;
  return names;
}

}  // namespace sextant::planning
