#include "sextant/beacon/scenario.hpp"

#include <cmath>

namespace sextant::beacon {

Scenario default_scenario() {
  Scenario m;
  BeaconParams& p = m.model;
  (void)p.beacons.push_back({3.0, 4.8});
  (void)p.obstacles.push_back({{2.0, 1.5}, 1.0, 50.0});
  (void)p.obstacles.push_back({{4.5, 2.5}, 1.0, 50.0});
  (void)p.obstacles.push_back({{1.5, 4.5}, 1.0, 50.0});
  p.goal = {5.0, 5.0};
  p.reward_scale = 50.0;
  p.goal_epsilon = 0.001;
  p.motion_noise_var = 0.01;
  p.noise_law = NoiseLaw::grows_with_distance;
  p.noise_base_var = 0.01;
  (void)p.actions.push_back({1.0, 0.0});
  (void)p.actions.push_back({0.0, 1.0});
  (void)p.actions.push_back({-1.0, 0.0});
  (void)p.actions.push_back({0.0, -1.0});
  p.discount = 1.0;
  m.initial_mean = {0.0, 0.0};
  m.initial_cov[0][0] = 0.09;
  m.initial_cov[1][1] = 0.09;
  m.true_start = {0.0, 0.0};
  m.steps = 10;
  m.goal_radius = 0.5;
  return m;
}

bool cholesky2(const double cov[2][2], double l[2][2]) {
  const double a = cov[0][0], b = cov[1][0], c = cov[1][1];
  if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(c)) return false;
  if (cov[0][1] < b || cov[0][1] > b) return false;  // not symmetric
  if (!(a > 0.0)) return false;
  const double l00 = std::sqrt(a);
  const double l10 = b / l00;
  const double rest = c - l10 * l10;
  if (!(rest > 0.0)) return false;
  l[0][0] = l00;
  l[0][1] = 0.0;
  l[1][0] = l10;
  l[1][1] = std::sqrt(rest);
  return true;
}

Status validate(const Scenario& m) {
  if (validate(m.model) != Status::ok) return Status::invalid_argument;
  double l[2][2];
  if (!cholesky2(m.initial_cov, l)) return Status::invalid_argument;
  if (!std::isfinite(m.initial_mean.x) || !std::isfinite(m.initial_mean.y) || !std::isfinite(m.true_start.x) ||
      !std::isfinite(m.true_start.y)) {
    return Status::invalid_argument;
  }
  if (m.steps < 1 || !(m.goal_radius > 0.0) || !std::isfinite(m.goal_radius)) return Status::invalid_argument;
  return Status::ok;
}

}  // namespace sextant::beacon
