#pragma once
// The suite's figure: per problem, one bar per planner with the mean
// discounted return and its 95% interval as an error bar.
#include <string>
#include <vector>

namespace sextant::report {

struct SuiteBar {
  std::string planner;
  double mean = 0.0;
  double ci95 = 0.0;  // half-width
};

// One panel of bars for one problem.
std::string suite_svg(const std::string& problem, const std::vector<SuiteBar>& bars, const std::string& subtitle);

}  // namespace sextant::report
