// diag(Sigma) from R by the supplement's recursions (Appendix B), dense and
// exploiting zeros, against an explicit inverse; and the rank-one downdate.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "alloc_guard.hpp"
#include "sextant/infospace/marginals.hpp"
#include "sextant/infospace/sqrt_information.hpp"
#include "test_infospace_support.hpp"

using namespace sextant::infospace;
using namespace sextant::infospace::test;
using sextant::Status;
using sextant::test::AllocationGuard;

namespace {

DenseMatrix explicit_covariance(const RowMajorMatrix& r) {
  const DenseMatrix lambda = DenseMatrix(r.transpose() * r);
  return lambda.inverse();
}

// Runs both recursions on r and checks them against the explicit inverse.
void check_recursions(const RowMajorMatrix& r, double tolerance) {
  const Index n = r.rows();
  const DenseMatrix expected = explicit_covariance(r);
  RowMajorMatrix sigma(n, n);
  Eigen::VectorXd diag_dense(n), diag_sparse(n);
  std::vector<Index> gather(static_cast<std::size_t>(n));
  {
    AllocationGuard guard;
    CHECK(marginal_variances_dense(cview(r), view(sigma), view(diag_dense)) == Status::ok);
    CHECK(guard.allocations() == 0);
  }
  // The dense recursion leaves the whole of Sigma behind: check every entry.
  CHECK((DenseMatrix(sigma) - expected).cwiseAbs().maxCoeff() < tolerance);
  {
    AllocationGuard guard;
    CHECK(marginal_variances_sparse(cview(r), view(sigma), gather, view(diag_sparse)) == Status::ok);
    CHECK(guard.allocations() == 0);
  }
  CHECK((diag_dense - expected.diagonal()).cwiseAbs().maxCoeff() < tolerance);
  CHECK((diag_sparse - expected.diagonal()).cwiseAbs().maxCoeff() < tolerance);
}

}  // namespace

TEST_CASE("dense recursion: diag(Sigma) and every Sigma_il match the explicit inverse") {
  for (const Index n : {1, 2, 3, 10, 80}) {
    const RowMajorMatrix r = sqrt_information_of(random_spd(n, 100 + static_cast<std::uint64_t>(n)));
    check_recursions(r, 1e-9);
  }
}

TEST_CASE("sparse recursion: banded R (a chain) and a random sparse pattern") {
  // A tridiagonal information matrix (a Markov chain) has a bidiagonal R.
  const Index n = 60;
  DenseMatrix chain = DenseMatrix::Zero(n, n);
  for (Index i = 0; i < n; ++i) {
    chain(i, i) = 2.5;
    if (i + 1 < n) chain(i, i + 1) = chain(i + 1, i) = -1.0;
  }
  const RowMajorMatrix banded = sqrt_information_of(chain);
  CHECK(upper_fill_fraction(cview(banded)) < 0.05);
  check_recursions(banded, 1e-9);

  // A random upper-triangular R with about 85% of its entries exactly zero.
  const sextant::RandomStream stream(3, 4, sextant::Purpose::problem);
  RowMajorMatrix random_sparse = RowMajorMatrix::Zero(n, n);
  for (Index i = 0; i < n; ++i) {
    random_sparse(i, i) = 1.0 + stream.uniform(static_cast<std::uint32_t>(i));
    for (Index l = i + 1; l < n; ++l) {
      const auto index = static_cast<std::uint32_t>(n + i * n + l);
      if (stream.uniform(index) < 0.15) random_sparse(i, l) = 0.4 * stream.normal(index);
    }
  }
  check_recursions(random_sparse, 1e-8);
}

TEST_CASE("sparse recursion needs the fill pattern, not just R's zeros") {
  // Rows 1 and 2 of R share no entry (r_12 = 0), but both reach state 3, so
  // Sigma_12 = 1 is not zero, and the sums for Sigma_01 and Sigma_02 need it.
  // Computing Sigma only where R is nonzero would give Sigma_00 = 5 instead of
  // 7; the symbolic fill step (row 0 merges {2, 3} into row 1) adds (1, 2).
  RowMajorMatrix r(4, 4);
  r << 1.0, 1.0, 1.0, 0.0,  //
      0.0, 1.0, 0.0, 1.0,   //
      0.0, 0.0, 1.0, 1.0,   //
      0.0, 0.0, 0.0, 1.0;
  const DenseMatrix expected = explicit_covariance(r);
  CHECK(expected(1, 2) == doctest::Approx(1.0));
  CHECK(expected(0, 0) == doctest::Approx(7.0));
  check_recursions(r, 1e-12);
}

TEST_CASE("recursions reject an R with a non-positive diagonal") {
  RowMajorMatrix r = RowMajorMatrix::Identity(3, 3);
  r(2, 2) = 0.0;
  RowMajorMatrix sigma(3, 3);
  Eigen::VectorXd diag(3);
  std::vector<Index> gather(3);
  CHECK(marginal_variances_dense(cview(r), view(sigma), view(diag)) == Status::invalid_argument);
  CHECK(marginal_variances_sparse(cview(r), view(sigma), gather, view(diag)) == Status::invalid_argument);
}

TEST_CASE("rank-one downdate keeps diag(Sigma) equal to a fresh recursion") {
  const Index n = 64;
  RowMajorMatrix r = sqrt_information_of(random_spd(n, 21));
  RowMajorMatrix sigma(n, n);
  Eigen::VectorXd diag(n), fresh(n), work(n);
  REQUIRE(marginal_variances_dense(cview(r), view(sigma), view(diag)) == Status::ok);
  const double a = 1.0 / std::sqrt(0.05);
  for (const Index cell : {Index{3}, Index{40}, Index{3}, n - 1}) {
    {
      AllocationGuard guard;
      CHECK(downdate_marginal_variances(cview(r), cell, a, view(diag), view(work)) == Status::ok);
      givens_update_unary(view(r), cell, a, view(work));
      CHECK(guard.allocations() == 0);
    }
    REQUIRE(marginal_variances_dense(cview(r), view(sigma), view(fresh)) == Status::ok);
    CHECK((diag - fresh).cwiseAbs().maxCoeff() < 1e-10);
  }
}
