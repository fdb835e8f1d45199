#pragma once
// The estimation-error guarantee of the paper's Theorem 3 (docs/algorithm.md
// section 6, "The estimation error"): at the root (d = 0) of a depth-L
// sparse-sampling tree with C samples per node, |ub_hat - ub| and
// |lb_hat - lb| are at most L(L-1)/2 * lambda with probability at least
// 1 - 2|A|(|A|C)^L exp(-C lambda^2 / (2 V_max^2)).
// We report it for a chosen confidence: lambda is solved from the probability.
namespace sextant::sparse {

struct Theorem3Guarantee {
  double v_max = 0.0;  // R_max * sum_{k=0}^{L} gamma^k
  double lambda = 0.0;
  double error_bound = 0.0;  // L(L-1)/2 * lambda
  double confidence = 0.0;   // the probability the bound holds (>= requested; may be <= 0: vacuous)
};

// Lambda such that the failure probability equals 1 - confidence.
Theorem3Guarantee theorem3_guarantee(int depth, int obs_samples, int num_actions, double max_abs_reward,
                                     double discount, double confidence);

// The probability of Theorem 3 for a given lambda (clamped below at -inf: not clamped, may be negative).
double theorem3_confidence(int depth, int obs_samples, int num_actions, double v_max, double lambda);

}  // namespace sextant::sparse
