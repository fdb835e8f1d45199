#pragma once
// The square-root information form of a Gaussian belief N(x, Lambda^-1):
// an upper-triangular R with Lambda = R^T R (docs/algorithm.md section 9; the
// supplement's Appendix A). Nothing here allocates: every buffer is a view the
// caller owns.
#include "sextant/base/status.hpp"
#include "sextant/infospace/types.hpp"

namespace sextant::infospace {

// The outcome of factorising a covariance. On failure `failed_row` is the row
// (0-based) whose pivot was not positive: the trailing principal submatrix
// Sigma[failed_row.., failed_row..] is not positive definite.
struct FactorOutcome {
  Status status = Status::ok;
  Index failed_row = -1;
  double pivot = 0.0;
};

// From a covariance Sigma (n x n, symmetric; only its upper triangle is read)
// to R with R^T R = Sigma^-1. Sigma = U U^T is factorised from the bottom-right
// corner (U upper triangular, written over `sigma`'s upper triangle), and then
// R = U^-1, which is upper triangular because U is: this avoids forming Lambda.
// O(n^3 / 3). Fails with invalid_argument when Sigma is not positive definite.
FactorOutcome information_from_covariance(MatrixView sigma, MatrixView r);

// log |Lambda| = 2 sum_i log |r_ii|.
double log_det_information(ConstMatrixView r);

// True when r is square, upper triangular in use (its diagonal is finite and
// positive) and matches n.
bool is_valid_sqrt_information(ConstMatrixView r);

// The Givens-rotation update of Appendix A: [R; row] -> R^+, with row^T row the
// information a measurement adds (row = whitened Jacobian). `row` is consumed
// (it ends as zeros). O(n^2); a unary measurement of state i touches rows i..n-1.
void givens_update(MatrixView r, VectorView row);

// The same update for the unary measurement z = x_i + v, whitened entry a.
void givens_update_unary(MatrixView r, Index i, double a, VectorView work);

// Column i of Sigma = Lambda^-1 by two triangular solves with R (R^T y = e_i,
// then R x = y), O(n^2), without forming the inverse.
void covariance_column(ConstMatrixView r, Index i, VectorView out);

}  // namespace sextant::infospace
