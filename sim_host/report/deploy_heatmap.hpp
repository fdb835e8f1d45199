#pragma once
// An SVG heat map of a deployment: the prior and the posterior marginal
// variance of every cell side by side on one colour scale, the chosen cells
// marked with their order of choice.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sextant/infospace/types.hpp"

namespace sextant::report {

struct DeployHeatmapInput {
  int grid = 1;
  Eigen::VectorXd prior_variance;      // n = grid * grid, cell c = row * grid + col
  Eigen::VectorXd posterior_variance;  // same cells after the measurements
  std::vector<infospace::Index> chosen;
  std::string title;
};

// The whole SVG document.
std::string deploy_heatmap_svg(const DeployHeatmapInput& input);

}  // namespace sextant::report
