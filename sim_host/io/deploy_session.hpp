#pragma once
// One deployment problem on the host: the caller-provided storage of the core's
// DeployWorkspace (allocated once, before any loop), the set-up steps timed one
// by one (factorisation, diag(Sigma) recovery), and runs of the greedy loop by
// each method from the same prior. Shared by `sextant deploy` and
// `sextant bench deploy`.
#include <string>
#include <vector>

#include "io/deploy_prior.hpp"
#include "sextant/infospace/greedy_deploy.hpp"

namespace sextant::io {

struct DeployRun {
  infospace::Method method = infospace::Method::exact;
  std::vector<infospace::Decision> decisions;
  double time_s = 0.0;         // the greedy loop only, wall clock
  double cpu_s = 0.0;          // the same, CPU time of this thread (robust to a loaded machine)
  double log_det_prior = 0.0;  // log|Lambda| before / after, the original information
  double log_det_posterior = 0.0;
  Eigen::VectorXd posterior_variance;  // diag(Sigma) after the k measurements (if asked for)
};

class DeploySession {
 public:
  explicit DeploySession(infospace::Index n);

  infospace::Index n() const { return workspace_.n(); }
  const infospace::DeployWorkspace& workspace() const { return workspace_; }

  // Copies the prior into the workspace and factorises it into R (the core's
  // information_from_covariance), timed. A prior that is not positive definite
  // throws cli::InputError naming the file and the line of the failing row when
  // it came from a file, std::runtime_error otherwise.
  double factorise(const DeployPrior& prior);
  double factorise_cpu_s() const { return factorise_cpu_s_; }

  // diag(Sigma) from R by the recursions (dense, or sparse when R has few
  // nonzeros), timed; then remembers R, diag(Sigma) as the prior every run
  // starts from. Returns the seconds; `used` says which recursion ran.
  double recover_marginals(infospace::Recursion* used = nullptr);
  double marginals_cpu_s() const { return marginals_cpu_s_; }

  // Conservative weights (uniform by default); must sum to 1.
  void set_weights(const Eigen::VectorXd& weights);

  const Eigen::VectorXd& prior_variance() const { return prior_diag_; }
  double prior_log_det() const;

  // k greedy decisions by `method` from the prior, the loop timed. With
  // `posterior_variance`, diag(Sigma) after the run is returned too (for naive
  // it is recovered by the recursion on the final R, outside the timing).
  DeployRun run(infospace::Method method, double noise_variance, int k, bool posterior_variance);

 private:
  void restore_prior();

  std::vector<double> doubles_;
  std::vector<infospace::Index> indices_;
  std::vector<std::uint8_t> flags_;
  infospace::DeployWorkspace workspace_;
  infospace::RowMajorMatrix prior_r_;
  Eigen::VectorXd prior_diag_;
  Eigen::VectorXd weights_;
  double factorise_cpu_s_ = 0.0;
  double marginals_cpu_s_ = 0.0;
};

// Cells of `chosen` as (row, col) on an N x N grid.
inline std::pair<int, int> cell_row_col(infospace::Index cell, int grid) {
  return {static_cast<int>(cell / grid), static_cast<int>(cell % grid)};
}

}  // namespace sextant::io
