#pragma once
// Scoring every candidate unary measurement z = x_i + v (whitened entry a) by
// the information it adds (docs/algorithm.md section 9). Each scorer writes, for
// every candidate i, the gain log|L^+| - log|L| of its own objective, where L is
// Lambda for `naive` and `exact` and Lambda_c for `conservative`; the gains (not
// the absolute log-determinants, which are large and would swamp the
// differences) are what the greedy loop compares.
#include "sextant/infospace/types.hpp"

namespace sextant::infospace {

// The original: for each candidate, the Givens rotations of Appendix A applied
// to [R; a e_i^T]. Only the diagonal of R^+ enters log|Lambda^+|, so each
// rotation updates the rotated measurement row (eq. A4) and reads R's row; the
// rotated rows of R^+ are not stored. O((n - i)^2) for candidate i, O(n^3 / 3)
// for all. `work` holds n doubles.
double naive_gain_unary(ConstMatrixView r, Index i, double a, VectorView work);
void score_naive(ConstMatrixView r, double a, VectorView work, VectorView gains);

// The same for any measurement row (whitened Jacobian), consumed in `row`:
// log|Lambda + row row^T| - log|Lambda|. Used for pairwise measurements.
double naive_gain_row(ConstMatrixView r, VectorView row);

// The determinant lemma: |Lambda^+| = |Lambda| (1 + a^2 Sigma_ii), so
// gain_i = log(1 + a^2 Sigma_ii). O(1) per candidate.
void score_exact(ConstVectorView sigma_diag, double a, VectorView gains);

// The conservative information space Lambda_c = diag(w_i / Sigma_ii): a unary
// measurement changes one diagonal entry, gain_i = log(1 + a^2 Sigma_ii / w_i).
// O(1) per candidate. Returns log|Lambda_c| = sum_i log(w_i / Sigma_ii).
double score_conservative(ConstVectorView sigma_diag, ConstVectorView weights, double a, VectorView gains);

// log|Lambda_c|, O(n).
double log_det_conservative(ConstVectorView sigma_diag, ConstVectorView weights);

// A pairwise (relative) measurement z = x_i - x_j + v. In Lambda it sees the
// correlation: gain = log(1 + a^2 (Sigma_ii + Sigma_jj - 2 Sigma_ij)). In the
// conservative space there is no correlation to see:
// gain = log(1 + a^2 (Sigma_ii / w_i + Sigma_jj / w_j)).
double pairwise_gain_exact(ConstMatrixView r, Index i, Index j, double a, VectorView work);
double pairwise_gain_conservative(ConstVectorView sigma_diag, ConstVectorView weights, Index i, Index j, double a);

}  // namespace sextant::infospace
