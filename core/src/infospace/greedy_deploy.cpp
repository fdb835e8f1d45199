#include "sextant/infospace/greedy_deploy.hpp"

#include <cmath>

#include "sextant/infospace/marginals.hpp"
#include "sextant/infospace/scoring.hpp"
#include "sextant/infospace/sqrt_information.hpp"

namespace sextant::infospace {

Result<DeployWorkspace> DeployWorkspace::bind(Index n, std::span<double> doubles, std::span<Index> indices,
                                              std::span<std::uint8_t> flags) {
  if (n < 1) return {{}, Status::invalid_argument};
  if (doubles.size() < doubles_needed(n) || indices.size() < indices_needed(n) || flags.size() < flags_needed(n)) {
    return {{}, Status::capacity_exceeded};
  }
  double* p = doubles.data();
  const std::size_t nn = static_cast<std::size_t>(n * n);
  const std::size_t nv = static_cast<std::size_t>(n);
  double* r = p;
  double* scratch = r + nn;
  double* sigma_diag = scratch + nn;
  double* weights = sigma_diag + nv;
  double* gains = weights + nv;
  double* work = gains + nv;
  return {DeployWorkspace(n, r, scratch, sigma_diag, weights, gains, work, indices.data(), flags.data()), Status::ok};
}

void set_uniform_weights(const DeployWorkspace& ws) { ws.weights().setConstant(1.0 / static_cast<double>(ws.n())); }

Status prepare_marginals(const DeployWorkspace& ws, Recursion recursion) {
  for (std::uint8_t& t : ws.taken()) t = 0;
  const ConstMatrixView r = as_const(ws.r());
  return recursion == Recursion::dense ? marginal_variances_dense(r, ws.scratch(), ws.sigma_diag())
                                       : marginal_variances_sparse(r, ws.scratch(), ws.gather(), ws.sigma_diag());
}

Index pick_best(VectorView gains, std::span<const std::uint8_t> taken) {
  Index best = -1;
  for (Index i = 0; i < gains.size(); ++i) {
    if (taken[static_cast<std::size_t>(i)] != 0) continue;
    if (best < 0 || gains(i) > gains(best)) best = i;
  }
  if (best < 0) return -1;
  const double threshold = gains(best) - kTieTolerance * std::abs(gains(best));
  for (Index i = 0; i < best; ++i) {
    if (taken[static_cast<std::size_t>(i)] == 0 && gains(i) >= threshold) return i;
  }
  return best;
}

Status greedy_deploy(const DeployWorkspace& ws, Method method, double a, std::span<Decision> out) {
  if (!(a > 0.0) || !std::isfinite(a) || !is_valid_sqrt_information(as_const(ws.r()))) {
    return Status::invalid_argument;
  }
  Index free_cells = 0;
  for (const std::uint8_t t : ws.taken()) free_cells += t == 0 ? 1 : 0;
  if (static_cast<Index>(out.size()) > free_cells) return Status::invalid_argument;

  for (Decision& decision : out) {
    const ConstMatrixView r = as_const(ws.r());
    switch (method) {
      case Method::naive: score_naive(r, a, ws.work(), ws.gains()); break;
      case Method::conservative:
        score_conservative(as_const(ws.sigma_diag()), as_const(ws.weights()), a, ws.gains());
        break;
      case Method::exact: score_exact(as_const(ws.sigma_diag()), a, ws.gains()); break;
    }
    const Index cell = pick_best(ws.gains(), ws.taken());
    if (cell < 0) return Status::invalid_argument;
    ws.taken()[static_cast<std::size_t>(cell)] = 1;
    if (method != Method::naive) {
      // The downdate needs Sigma e_i of the belief before this measurement.
      const Status s = downdate_marginal_variances(r, cell, a, ws.sigma_diag(), ws.work());
      if (s != Status::ok) return s;
    }
    givens_update_unary(ws.r(), cell, a, ws.work());
    decision.cell = cell;
    decision.gain = ws.gains()(cell);
    decision.log_det_after = log_det_information(as_const(ws.r()));
  }
  return Status::ok;
}

}  // namespace sextant::infospace
