#include "planning/sparse_planners.hpp"

#include <array>

namespace sextant::planning {

std::span<const SparsePlannerInfo> sparse_planners() {
  static constexpr std::array<SparsePlannerInfo, 3> table = {{
      {"full", SparsePlanner::full, "sparse sampling on the whole tree: estimates, no certificate"},
      {"adaptive", SparsePlanner::adaptive,
       "the adaptive observation topology: certified bounds, refined until one action wins"},
      {"focused", SparsePlanner::focused,
       "best-first on a lazily grown tree: bounds on the full planner's values on the same samples"},
  }};
  return table;
}

std::optional<SparsePlanner> find_sparse_planner(std::string_view name) {
  for (const SparsePlannerInfo& p : sparse_planners()) {
    if (p.name == name) return p.kind;
  }
  return std::nullopt;
}

std::string_view name_of(SparsePlanner kind) {
  for (const SparsePlannerInfo& p : sparse_planners()) {
    if (p.kind == kind) return p.name;
  }
  return "unknown";
}

std::vector<std::string> sparse_planner_names() {
  std::vector<std::string> names;
  for (const SparsePlannerInfo& p : sparse_planners()) names.emplace_back(p.name);
  return names;
}

std::string sparse_planner_list() {
  std::string names;
  for (const std::string& n : sparse_planner_names()) names += (names.empty() ? "" : ", ") + n;
  return names;
}

}  // namespace sextant::planning
