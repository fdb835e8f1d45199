// The square-root information form: factorising a covariance into R, log|Lambda|,
// the Givens update of Appendix A, and columns of Sigma by triangular solves.
#include <doctest/doctest.h>

#include <cmath>

#include "alloc_guard.hpp"
#include "sextant/infospace/sqrt_information.hpp"
#include "test_infospace_support.hpp"

using namespace sextant::infospace;
using namespace sextant::infospace::test;
using sextant::Status;
using sextant::test::AllocationGuard;

TEST_CASE("information_from_covariance gives R with R^T R = Sigma^-1, upper triangular") {
  for (const Index n : {1, 2, 7, 60}) {
    const DenseMatrix sigma = random_spd(n, 11 + static_cast<std::uint64_t>(n));
    RowMajorMatrix work = sigma;
    RowMajorMatrix r(n, n);
    FactorOutcome outcome;
    {
      AllocationGuard guard;
      outcome = information_from_covariance(view(work), view(r));
      CHECK(guard.allocations() == 0);
    }
    REQUIRE(outcome.status == Status::ok);
    CHECK(r.triangularView<Eigen::StrictlyLower>().toDenseMatrix().cwiseAbs().maxCoeff() == doctest::Approx(0.0));
    const DenseMatrix product = DenseMatrix(r.transpose() * r) * sigma;
    CHECK((product - DenseMatrix::Identity(n, n)).cwiseAbs().maxCoeff() < 1e-9);
    CHECK(log_det_information(cview(r)) == doctest::Approx(-log_det_spd(sigma)).epsilon(1e-10));
  }
}

TEST_CASE("information_from_covariance rejects a matrix that is not positive definite, naming the row") {
  // Symmetric but indefinite: eigenvalues 3 and -1. The factorisation runs from
  // the bottom-right corner, so the first non-positive pivot is row 0.
  RowMajorMatrix sigma(2, 2);
  sigma << 1.0, 2.0, 2.0, 1.0;
  RowMajorMatrix r(2, 2);
  const FactorOutcome bad = information_from_covariance(view(sigma), view(r));
  CHECK(bad.status == Status::invalid_argument);
  CHECK(bad.failed_row == 0);
  CHECK(bad.pivot == doctest::Approx(-3.0));

  // Singular (rank one) in the last 2 x 2 block of a 3 x 3 matrix: row 1 fails.
  RowMajorMatrix singular(3, 3);
  singular << 2.0, 0.1, 0.1,  //
      0.1, 1.0, 1.0,          //
      0.1, 1.0, 1.0;
  RowMajorMatrix r3(3, 3);
  const FactorOutcome sing = information_from_covariance(view(singular), view(r3));
  CHECK(sing.status == Status::invalid_argument);
  CHECK(sing.failed_row == 1);

  RowMajorMatrix negative(1, 1);
  negative << -1.0;
  RowMajorMatrix r1(1, 1);
  CHECK(information_from_covariance(view(negative), view(r1)).status == Status::invalid_argument);
}

TEST_CASE("givens_update equals the Cholesky factor of Lambda + row row^T") {
  const Index n = 40;
  const DenseMatrix lambda = random_spd(n, 5);
  RowMajorMatrix r = sqrt_information_of(lambda);
  Eigen::VectorXd work(n);
  for (const Index i : {Index{0}, Index{17}, n - 1}) {
    const double a = 1.7;
    DenseMatrix expected_lambda = DenseMatrix(r.transpose() * r);
    expected_lambda(i, i) += a * a;
    {
      AllocationGuard guard;
      givens_update_unary(view(r), i, a, view(work));
      CHECK(guard.allocations() == 0);
    }
    CHECK(work.cwiseAbs().maxCoeff() == doctest::Approx(0.0));  // the measurement row is annihilated
    const DenseMatrix got = DenseMatrix(r.transpose() * r);
    CHECK((got - expected_lambda).cwiseAbs().maxCoeff() < 1e-10);
    CHECK(r.triangularView<Eigen::StrictlyLower>().toDenseMatrix().cwiseAbs().maxCoeff() == doctest::Approx(0.0));
    CHECK(r.diagonal().minCoeff() > 0.0);
  }
  // A dense row (any Jacobian).
  Eigen::VectorXd row(n);
  for (Index j = 0; j < n; ++j) row(j) = std::sin(static_cast<double>(j) + 0.5);
  const DenseMatrix expected = DenseMatrix(r.transpose() * r) + row * row.transpose();
  givens_update(view(r), view(row));
  CHECK((DenseMatrix(r.transpose() * r) - expected).cwiseAbs().maxCoeff() < 1e-10);
}

TEST_CASE("covariance_column matches the explicit inverse") {
  const Index n = 50;
  const DenseMatrix lambda = random_spd(n, 8);
  const RowMajorMatrix r = sqrt_information_of(lambda);
  const DenseMatrix sigma = lambda.inverse();
  Eigen::VectorXd column(n);
  for (const Index i : {Index{0}, Index{25}, n - 1}) {
    {
      AllocationGuard guard;
      covariance_column(cview(r), i, view(column));
      CHECK(guard.allocations() == 0);
    }
    CHECK((column - sigma.col(i)).cwiseAbs().maxCoeff() < 1e-10);
  }
}

TEST_CASE("is_valid_sqrt_information rejects a zero or negative diagonal") {
  RowMajorMatrix r = RowMajorMatrix::Identity(3, 3);
  CHECK(is_valid_sqrt_information(cview(r)));
  r(1, 1) = 0.0;
  CHECK_FALSE(is_valid_sqrt_information(cview(r)));
  r(1, 1) = -2.0;
  CHECK_FALSE(is_valid_sqrt_information(cview(r)));
}
