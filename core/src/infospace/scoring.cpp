#include "sextant/infospace/scoring.hpp"

#include <cmath>

namespace sextant::infospace {

namespace {
bool is_zero(double x) { return !(x < 0.0 || x > 0.0); }

// Rotates the measurement row through R from column `first` on and returns
// sum_j log((r_jj^+)^2 / r_jj^2) = log|Lambda^+| - log|Lambda|. Each term is
// log1p((a_j / r_jj)^2), accurate also when the measurement adds little.
double rotate_row_for_gain(ConstMatrixView r, Index first, VectorView row) {
  const Index n = r.rows();
  double gain = 0.0;
  double* a_row = row.data();
  for (Index j = first; j < n; ++j) {
    const double a_j = a_row[j];
    if (is_zero(a_j)) continue;
    const double r_jj = r(j, j);
    const double ratio = a_j / r_jj;
    gain += std::log1p(ratio * ratio);
    const double r_plus = std::hypot(r_jj, a_j);
    const double c = r_jj / r_plus;
    const double s = a_j / r_plus;
    const double* r_row = r.row(j).data();
    // eq. (A4): a_l^(j) = (-a_j r_jl + r_jj a_l) / r_jj^+
    for (Index l = j + 1; l < n; ++l) a_row[l] = c * a_row[l] - s * r_row[l];
    a_row[j] = 0.0;
  }
  return gain;
}
}  // namespace

double naive_gain_unary(ConstMatrixView r, Index i, double a, VectorView work) {
  const Index n = r.rows();
  work.tail(n - i).setZero();
  work(i) = a;
  return rotate_row_for_gain(r, i, work);
}

void score_naive(ConstMatrixView r, double a, VectorView work, VectorView gains) {
  for (Index i = 0; i < r.rows(); ++i) gains(i) = naive_gain_unary(r, i, a, work);
}

double naive_gain_row(ConstMatrixView r, VectorView row) { return rotate_row_for_gain(r, 0, row); }

void score_exact(ConstVectorView sigma_diag, double a, VectorView gains) {
  const double a2 = a * a;
  for (Index i = 0; i < sigma_diag.size(); ++i) gains(i) = std::log1p(a2 * sigma_diag(i));
}

double log_det_conservative(ConstVectorView sigma_diag, ConstVectorView weights) {
  double sum = 0.0;
  for (Index i = 0; i < sigma_diag.size(); ++i) sum += std::log(weights(i) / sigma_diag(i));
  return sum;
}

double score_conservative(ConstVectorView sigma_diag, ConstVectorView weights, double a, VectorView gains) {
  const double a2 = a * a;
  for (Index i = 0; i < sigma_diag.size(); ++i) gains(i) = std::log1p(a2 * sigma_diag(i) / weights(i));
  return log_det_conservative(sigma_diag, weights);
}

double pairwise_gain_exact(ConstMatrixView r, Index i, Index j, double a, VectorView work) {
  work.setZero();
  work(i) = a;
  work(j) = -a;
  return naive_gain_row(r, work);
}

double pairwise_gain_conservative(ConstVectorView sigma_diag, ConstVectorView weights, Index i, Index j, double a) {
  return std::log1p(a * a * (sigma_diag(i) / weights(i) + sigma_diag(j) / weights(j)));
}

}  // namespace sextant::infospace
