#pragma once
// The command line's view of the planner table (core's sparse/planners.hpp):
// its names as a list of accepted values and as one line for messages.
#include <string>
#include <vector>

#include "sextant/sparse/planners.hpp"

namespace sextant::planning {

// The names, for a command line's list of accepted values.
std::vector<std::string> sparse_planner_names();
// The same names as one line ("full, adaptive, focused"), for messages.
std::string sparse_planner_list();

}  // namespace sextant::planning
