#include "sextant/infospace/sqrt_information.hpp"

#include <cmath>

namespace sextant::infospace {

namespace {
// An exact zero (written without == so that -Wfloat-equal stays meaningful).
bool is_zero(double x) { return !(x < 0.0 || x > 0.0); }
}  // namespace

FactorOutcome information_from_covariance(MatrixView sigma, MatrixView r) {
  const Index n = sigma.rows();
  if (sigma.cols() != n || r.rows() != n || r.cols() != n || n == 0) return {Status::invalid_argument, -1, 0.0};
  // Sigma = U U^T, column by column from the last: U(i, j) for i <= j uses only
  // the columns right of j, which are finished. Row tails are contiguous.
  for (Index j = n - 1; j >= 0; --j) {
    const Index tail = n - 1 - j;
    const double pivot = sigma(j, j) - sigma.row(j).tail(tail).squaredNorm();
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return {Status::invalid_argument, j, pivot};
    const double u_jj = std::sqrt(pivot);
    sigma(j, j) = u_jj;
    for (Index i = 0; i < j; ++i) {
      sigma(i, j) = (sigma(i, j) - sigma.row(i).tail(tail).dot(sigma.row(j).tail(tail))) / u_jj;
    }
  }
  // R = U^-1 row by row from the last: row i of U R = e_i gives
  // R(i, :) = (e_i - sum_{k > i} U(i, k) R(k, :)) / U(i, i), and R(k, :) is zero left of k.
  for (Index i = n - 1; i >= 0; --i) {
    r.row(i).setZero();
    r(i, i) = 1.0;
    for (Index k = i + 1; k < n; ++k) {
      const double u_ik = sigma(i, k);
      if (is_zero(u_ik)) continue;
      r.row(i).tail(n - k) -= u_ik * r.row(k).tail(n - k);
    }
    r.row(i).tail(n - i) /= sigma(i, i);
  }
  return {};
}

double log_det_information(ConstMatrixView r) {
  double sum = 0.0;
  for (Index i = 0; i < r.rows(); ++i) sum += std::log(std::abs(r(i, i)));
  return 2.0 * sum;
}

bool is_valid_sqrt_information(ConstMatrixView r) {
  if (r.rows() != r.cols() || r.rows() == 0) return false;
  for (Index i = 0; i < r.rows(); ++i) {
    if (!(r(i, i) > 0.0) || !std::isfinite(r(i, i))) return false;
  }
  return true;
}

void givens_update(MatrixView r, VectorView row) {
  const Index n = r.rows();
  for (Index j = 0; j < n; ++j) {
    const double a_j = row(j);
    if (is_zero(a_j)) continue;  // nothing to annihilate in this column
    const double r_jj = r(j, j);
    const double r_plus = std::hypot(r_jj, a_j);
    const double c = r_jj / r_plus;
    const double s = a_j / r_plus;
    r(j, j) = r_plus;
    row(j) = 0.0;
    double* r_row = r.row(j).data();
    double* a_row = row.data();
    for (Index l = j + 1; l < n; ++l) {
      const double r_jl = r_row[l];
      const double a_l = a_row[l];
      r_row[l] = c * r_jl + s * a_l;
      a_row[l] = c * a_l - s * r_jl;  // Appendix A: a_l^(j) = (-a_j r_jl + r_jj a_l) / r_jj^+
    }
  }
}

void givens_update_unary(MatrixView r, Index i, double a, VectorView work) {
  work.setZero();
  work(i) = a;
  givens_update(r, work);
}

void covariance_column(ConstMatrixView r, Index i, VectorView out) {
  const Index n = r.rows();
  out.setZero();
  out(i) = 1.0;
  // R^T y = e_i, by rows of R: y_k is final once the rows above have been
  // subtracted; y is zero above i.
  for (Index k = i; k < n; ++k) {
    const double y_k = out(k) / r(k, k);
    out(k) = y_k;
    if (!is_zero(y_k)) out.tail(n - 1 - k) -= y_k * r.row(k).tail(n - 1 - k).transpose();
  }
  // R x = y, back substitution with contiguous row dot products.
  for (Index j = n - 1; j >= 0; --j) {
    out(j) = (out(j) - r.row(j).tail(n - 1 - j).dot(out.tail(n - 1 - j))) / r(j, j);
  }
}

}  // namespace sextant::infospace
