#include "sextant/infospace/marginals.hpp"

#include <cmath>

#include "sextant/infospace/sqrt_information.hpp"

namespace sextant::infospace {

namespace {
bool is_zero(double x) { return !(x < 0.0 || x > 0.0); }

bool shapes_agree(ConstMatrixView r, MatrixView sigma, VectorView diag) {
  const Index n = r.rows();
  return n > 0 && r.cols() == n && sigma.rows() == n && sigma.cols() == n && diag.size() == n;
}
}  // namespace

Status marginal_variances_dense(ConstMatrixView r, MatrixView sigma, VectorView diag) {
  if (!shapes_agree(r, sigma, diag) || !is_valid_sqrt_information(r)) return Status::invalid_argument;
  const Index n = r.rows();
  for (Index i = n - 1; i >= 0; --i) {
    const Index tail = n - 1 - i;
    const double inv_r = 1.0 / r(i, i);
    // Sigma_jl for j > i is row l's tail by symmetry: rows l > i are complete
    // (their upper part computed, their lower part mirrored).
    for (Index l = n - 1; l > i; --l) {
      const double value = -inv_r * r.row(i).tail(tail).dot(sigma.row(l).tail(tail));
      sigma(i, l) = value;
      sigma(l, i) = value;
    }
    sigma(i, i) = inv_r * (inv_r - r.row(i).tail(tail).dot(sigma.row(i).tail(tail)));
    diag(i) = sigma(i, i);
    if (!(diag(i) > 0.0) || !std::isfinite(diag(i))) return Status::numerical_failure;
  }
  return Status::ok;
}

Status marginal_variances_sparse(ConstMatrixView r, MatrixView sigma, std::span<Index> gather, VectorView diag) {
  if (!shapes_agree(r, sigma, diag) || !is_valid_sqrt_information(r)) return Status::invalid_argument;
  const Index n = r.rows();
  if (static_cast<Index>(gather.size()) < n) return Status::invalid_argument;
  // 1. The needed pattern, marked with 1.0 in sigma's strict upper triangle.
  sigma.setZero();
  for (Index i = 0; i < n; ++i) {
    for (Index l = i + 1; l < n; ++l) {
      if (!is_zero(r(i, l))) sigma(i, l) = 1.0;
    }
  }
  // Symbolic fill: the row pattern of k, less its first entry p (the
  // elimination-tree parent), is contained in the pattern of row p.
  for (Index k = 0; k < n; ++k) {
    Index parent = -1;
    for (Index l = k + 1; l < n; ++l) {
      if (sigma(k, l) > 0.5) {
        if (parent < 0) {
          parent = l;
        } else {
          sigma(parent, l) = 1.0;
        }
      }
    }
  }
  // 2. The recursions on the pattern, rows from the last. Row i's marks are read
  // just before they are overwritten; the sums read rows l > i only. Mirrored
  // values go below the diagonal of rows > i, where no mark lives.
  for (Index i = n - 1; i >= 0; --i) {
    Index count = 0;
    for (Index j = i + 1; j < n; ++j) {
      if (!is_zero(r(i, j))) gather[static_cast<std::size_t>(count++)] = j;
    }
    const double inv_r = 1.0 / r(i, i);
    for (Index l = n - 1; l > i; --l) {
      if (!(sigma(i, l) > 0.5)) continue;  // off the pattern: never read, stays zero
      double sum = 0.0;
      for (Index t = 0; t < count; ++t) {
        const Index j = gather[static_cast<std::size_t>(t)];
        sum += r(i, j) * sigma(l, j);  // Sigma_jl = Sigma_lj, stored in row l
      }
      sigma(i, l) = -inv_r * sum;
      sigma(l, i) = sigma(i, l);
    }
    double sum = 0.0;
    for (Index t = 0; t < count; ++t) {
      const Index j = gather[static_cast<std::size_t>(t)];
      sum += r(i, j) * sigma(i, j);
    }
    sigma(i, i) = inv_r * (inv_r - sum);
    diag(i) = sigma(i, i);
    if (!(diag(i) > 0.0) || !std::isfinite(diag(i))) return Status::numerical_failure;
  }
  return Status::ok;
}

double upper_fill_fraction(ConstMatrixView r) {
  const Index n = r.rows();
  if (n < 2) return 1.0;
  Index nonzeros = 0;
  for (Index i = 0; i < n; ++i) {
    for (Index l = i + 1; l < n; ++l) nonzeros += is_zero(r(i, l)) ? 0 : 1;
  }
  return static_cast<double>(nonzeros) / (static_cast<double>(n) * static_cast<double>(n - 1) / 2.0);
}

Status downdate_marginal_variances(ConstMatrixView r, Index i, double a, VectorView diag, VectorView work) {
  const Index n = r.rows();
  if (i < 0 || i >= n || diag.size() != n || work.size() != n || !(a > 0.0)) return Status::invalid_argument;
  covariance_column(r, i, work);
  const double a2 = a * a;
  const double scale = a2 / (1.0 + a2 * work(i));
  diag.noalias() -= scale * work.cwiseAbs2();
  for (Index j = 0; j < n; ++j) {
    if (!(diag(j) > 0.0)) return Status::numerical_failure;
  }
  return Status::ok;
}

}  // namespace sextant::infospace
