#include "sextant/sparse/theorem3.hpp"

#include <cmath>

namespace sextant::sparse {

double theorem3_confidence(int depth, int obs_samples, int num_actions, double v_max, double lambda) {
  const double a = num_actions, c = obs_samples, l = depth;
  // log of 2|A|(|A|C)^L exp(-C lambda^2 / (2 V^2)), to stay finite for large L.
  const double log_failure = std::log(2.0 * a) + l * std::log(a * c) - c * lambda * lambda / (2.0 * v_max * v_max);
  return 1.0 - std::exp(log_failure);
}

Theorem3Guarantee theorem3_guarantee(int depth, int obs_samples, int num_actions, double max_abs_reward,
                                     double discount, double confidence) {
  Theorem3Guarantee g;
  double horizon = 0.0, factor = 1.0;
  for (int k = 0; k <= depth; ++k) {
    horizon += factor;
    factor *= discount;
  }
  g.v_max = max_abs_reward * horizon;
  const double a = num_actions, c = obs_samples, l = depth;
  const double failure = 1.0 - confidence;
  const double log_terms = std::log(2.0 * a) + l * std::log(a * c) - std::log(failure);
  g.lambda = g.v_max * std::sqrt(2.0 * log_terms / c);
  g.error_bound = l * (l - 1.0) / 2.0 * g.lambda;
  g.confidence = theorem3_confidence(depth, obs_samples, num_actions, g.v_max, g.lambda);
  return g;
}

}  // namespace sextant::sparse
