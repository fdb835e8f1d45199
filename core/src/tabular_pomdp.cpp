#include "sextant/pomdp/tabular_pomdp.hpp"

#include <cmath>

namespace sextant {
namespace {

bool is_distribution(std::span<const double> row, double tolerance) {
  double sum = 0.0;
  for (double p : row) {
    if (!(p >= 0.0) || !std::isfinite(p)) return false;
    sum += p;
  }
  return std::fabs(sum - 1.0) <= tolerance;
}

}  // namespace

double TabularPomdp::max_abs_reward() const {
  double m = 0.0;
  for (double r : reward) m = std::fmax(m, std::fabs(r));
  return m;
}

Status validate(const TabularPomdp& m, double tolerance) {
  if (m.num_states <= 0 || m.num_actions <= 0 || m.num_observations <= 0) return Status::invalid_argument;
  if (!(m.discount > 0.0 && m.discount <= 1.0)) return Status::invalid_argument;
  const auto S = static_cast<std::size_t>(m.num_states);
  const auto A = static_cast<std::size_t>(m.num_actions);
  const auto Z = static_cast<std::size_t>(m.num_observations);
  if (m.transition.size() != A * S * S || m.observation.size() != A * S * Z || m.reward.size() != S * A ||
      m.initial_belief.size() != S) {
    return Status::invalid_argument;
  }
  for (int a = 0; a < m.num_actions; ++a) {
    for (int s = 0; s < m.num_states; ++s) {
      if (!is_distribution(m.transition_row(a, s), tolerance)) return Status::invalid_argument;
      if (!is_distribution(m.observation_row(a, s), tolerance)) return Status::invalid_argument;
    }
  }
  for (double r : m.reward) {
    if (!std::isfinite(r)) return Status::invalid_argument;
  }
  if (!is_distribution(m.initial_belief, tolerance)) return Status::invalid_argument;
  return Status::ok;
}

}  // namespace sextant
