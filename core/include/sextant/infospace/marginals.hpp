#pragma once
// Marginal variances diag(Sigma), Sigma = Lambda^-1 = (R^T R)^-1, recovered from
// R by the recursions of the supplement's Appendix B (eqs. Sigma_ll and
// Sigma_il; Golub and Plemmons 1980, Kaess et al. 2009), without forming the
// inverse; and kept current after a measurement by a rank-one downdate.
#include <span>

#include "sextant/base/status.hpp"
#include "sextant/infospace/types.hpp"

namespace sextant::infospace {

// Dense R: every entry of Sigma's upper triangle is computed, rows from the last
// to the first,
//   Sigma_il = -(1 / r_ii) sum_{j > i} r_ij Sigma_jl            (i < l)
//   Sigma_ii =  (1 / r_ii) (1 / r_ii - sum_{j > i} r_ij Sigma_ji),
// written into `sigma` (n x n, both triangles, so that every sum is a dot
// product of two contiguous rows). O(n^3 / 3). `diag` receives diag(Sigma).
Status marginal_variances_dense(ConstMatrixView r, MatrixView sigma, VectorView diag);

// Sparse R: only the entries of Sigma on the symbolic fill pattern of R are
// computed (the pattern closed under "r_ki, r_kl nonzero, k < i < l => (i, l)
// needed", built by merging each row's pattern into its elimination-tree parent),
// and each sum runs over the nonzeros of row i only. Exact zeros of R are what
// count as zeros. Entries of `sigma` off the pattern are left at zero.
// `gather` holds at least n indices. Same result as the dense recursion.
Status marginal_variances_sparse(ConstMatrixView r, MatrixView sigma, std::span<Index> gather, VectorView diag);

// Fraction of the strictly upper triangle of R that is nonzero (1 for dense).
double upper_fill_fraction(ConstMatrixView r);

// After the unary measurement z = x_i + v with whitened entry a (a^2 = 1 / noise
// variance): Sigma^+ = Sigma - Sigma e_i e_i^T Sigma a^2 / (1 + a^2 Sigma_ii),
// applied to the diagonal only. Sigma e_i comes from R (the belief before the
// measurement) by two triangular solves; O(n^2). `work` holds n doubles.
Status downdate_marginal_variances(ConstMatrixView r, Index i, double a, VectorView diag, VectorView work);

}  // namespace sextant::infospace
