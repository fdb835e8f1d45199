#include "io/deploy_session.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "io/cpu_clock.hpp"
#include "io/input_error.hpp"
#include "sextant/infospace/marginals.hpp"
#include "sextant/infospace/sqrt_information.hpp"

namespace sextant::io {

using infospace::Index;

namespace {
// Below this fraction of nonzeros in R's strict upper triangle the sparse
// recursion is used; the fill it adds is at most the whole triangle, so it is
// never wrong, only slower than the dense one on dense R.
constexpr double kSparseFillThreshold = 0.25;
}  // namespace

DeploySession::DeploySession(Index n)
    : doubles_(infospace::DeployWorkspace::doubles_needed(n)),
      indices_(infospace::DeployWorkspace::indices_needed(n)),
      flags_(infospace::DeployWorkspace::flags_needed(n)) {
  const auto bound = infospace::DeployWorkspace::bind(n, doubles_, indices_, flags_);
  if (!bound.ok()) throw std::runtime_error(std::string("deploy workspace: ") + to_string(bound.status));
  workspace_ = bound.value;
  weights_ = Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n));
}

double DeploySession::factorise(const DeployPrior& prior) {
  if (prior.covariance.rows() != n() || prior.covariance.cols() != n()) {
    throw std::runtime_error("deploy: the prior is not " + std::to_string(n()) + " x " + std::to_string(n()));
  }
  workspace_.scratch() = prior.covariance;
  const double cpu_start = thread_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  const infospace::FactorOutcome outcome = infospace::information_from_covariance(workspace_.scratch(), workspace_.r());
  const double elapsed = seconds_since(start);
  factorise_cpu_s_ = thread_cpu_seconds() - cpu_start;
  if (outcome.status != Status::ok) {
    std::ostringstream message;
    message.precision(6);
    message << "row " << outcome.failed_row
            << ": expected a symmetric positive definite covariance; the principal block of rows and columns "
            << outcome.failed_row << ".." << n() - 1 << " is not positive definite (Cholesky pivot " << outcome.pivot
            << ")";
    if (!prior.path.empty()) {
      const int line = prior.row_lines.empty() ? 0 : prior.row_lines[static_cast<std::size_t>(outcome.failed_row)];
      throw cli::InputError(prior.path + ":" + std::to_string(line) + ": " + message.str());
    }
    throw std::runtime_error(prior.description + ": " + message.str());
  }
  return elapsed;
}

double DeploySession::recover_marginals(infospace::Recursion* used) {
  const infospace::ConstMatrixView r = infospace::as_const(workspace_.r());
  const infospace::Recursion recursion = infospace::upper_fill_fraction(r) < kSparseFillThreshold
                                             ? infospace::Recursion::sparse
                                             : infospace::Recursion::dense;
  const double cpu_start = thread_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  const Status status = infospace::prepare_marginals(workspace_, recursion);
  const double elapsed = seconds_since(start);
  marginals_cpu_s_ = thread_cpu_seconds() - cpu_start;
  if (status != Status::ok) throw std::runtime_error(std::string("diag(Sigma) recovery: ") + to_string(status));
  if (used != nullptr) *used = recursion;
  prior_r_ = workspace_.r();
  prior_diag_ = workspace_.sigma_diag();
  return elapsed;
}

void DeploySession::set_weights(const Eigen::VectorXd& weights) {
  if (weights.size() != n() || !(weights.minCoeff() > 0.0) || std::abs(weights.sum() - 1.0) > 1e-9) {
    throw std::runtime_error("deploy: conservative weights must be positive and sum to 1");
  }
  weights_ = weights;
}

double DeploySession::prior_log_det() const {
  return infospace::log_det_information(infospace::ConstMatrixView(prior_r_.data(), n(), n()));
}

void DeploySession::restore_prior() {
  workspace_.r() = prior_r_;
  workspace_.sigma_diag() = prior_diag_;
  workspace_.weights() = weights_;
  for (std::uint8_t& t : workspace_.taken()) t = 0;
}

DeployRun DeploySession::run(infospace::Method method, double noise_variance, int k, bool posterior_variance) {
  if (prior_r_.rows() != n()) throw std::logic_error("deploy: run() before recover_marginals()");
  restore_prior();
  DeployRun result;
  result.method = method;
  result.decisions.resize(static_cast<std::size_t>(k));
  const double a = 1.0 / std::sqrt(noise_variance);
  const double cpu_start = thread_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  const Status status = infospace::greedy_deploy(workspace_, method, a, result.decisions);
  result.time_s = seconds_since(start);
  result.cpu_s = thread_cpu_seconds() - cpu_start;
  if (status != Status::ok) throw std::runtime_error(std::string("greedy deployment: ") + to_string(status));
  result.log_det_prior = prior_log_det();
  result.log_det_posterior = infospace::log_det_information(infospace::as_const(workspace_.r()));
  if (posterior_variance) {
    if (method == infospace::Method::naive) {
      Eigen::VectorXd diag(n());
      const Status s = infospace::marginal_variances_dense(infospace::as_const(workspace_.r()), workspace_.scratch(),
                                                           infospace::VectorView(diag.data(), n()));
      if (s != Status::ok) throw std::runtime_error(std::string("posterior diag(Sigma): ") + to_string(s));
      result.posterior_variance = diag;
    } else {
      result.posterior_variance = workspace_.sigma_diag();
    }
  }
  return result;
}

}  // namespace sextant::io
