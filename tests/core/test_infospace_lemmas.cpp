// The supplement's Lemmas A and B and its conjecture, checked numerically on
// random R; the three scoring methods against each other and against the slow
// cross-check; and the cases where the conservative ranking differs.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "alloc_guard.hpp"
#include "sextant/infospace/marginals.hpp"
#include "sextant/infospace/scoring.hpp"
#include "sextant/infospace/sqrt_information.hpp"
#include "test_infospace_support.hpp"

using namespace sextant::infospace;
using namespace sextant::infospace::test;
using sextant::Status;
using sextant::test::AllocationGuard;

namespace {

struct Prior {
  RowMajorMatrix r;
  Eigen::VectorXd sigma_diag;
};

Prior random_prior(Index n, std::uint64_t seed) {
  Prior p{sqrt_information_of(random_spd(n, seed)), Eigen::VectorXd(n)};
  RowMajorMatrix sigma(n, n);
  REQUIRE(marginal_variances_dense(cview(p.r), view(sigma), view(p.sigma_diag)) == Status::ok);
  return p;
}

// The slow cross-check: form Lambda^+ = R^T R + a^2 e_i e_i^T and factorise it.
double cross_check_log_det(const RowMajorMatrix& r, Index i, double a) {
  DenseMatrix lambda_plus = DenseMatrix(r.transpose() * r);
  lambda_plus(i, i) += a * a;
  return log_det_spd(lambda_plus);
}

// log of the supplement's alpha_n / beta_n (Appendix B), from R's diagonal and
// diag(Sigma): alpha_n = n^-n prod_{i>=2} r_ii^{2(i-1)},
// beta_n = prod_i gamma_{c,n-i+1}, gamma_{c,n-i+1} = Sigma_ii eta_n / eta_{i-1},
// eta_i = prod_{j<=i} r_jj^2 (1-based indices; eta_0 = 1).
double log_alpha_over_beta(const RowMajorMatrix& r, const Eigen::VectorXd& sigma_diag) {
  const Index n = r.rows();
  std::vector<double> log_eta(static_cast<std::size_t>(n) + 1, 0.0);
  for (Index i = 1; i <= n; ++i) {
    log_eta[static_cast<std::size_t>(i)] = log_eta[static_cast<std::size_t>(i - 1)] + 2.0 * std::log(r(i - 1, i - 1));
  }
  double log_alpha = -static_cast<double>(n) * std::log(static_cast<double>(n));
  for (Index i = 2; i <= n; ++i) log_alpha += static_cast<double>(i - 1) * 2.0 * std::log(r(i - 1, i - 1));
  double log_beta = 0.0;
  for (Index i = 1; i <= n; ++i) {
    log_beta +=
        std::log(sigma_diag(i - 1)) + log_eta[static_cast<std::size_t>(n)] - log_eta[static_cast<std::size_t>(i - 1)];
  }
  return log_alpha - log_beta;
}

}  // namespace

TEST_CASE("Lemma A: |Lambda^+| = eta + a^2 gamma with gamma > 0 independent of a") {
  // eta = |Lambda|; the Givens rotations give |Lambda^+| / eta = 1 + a^2 gamma / eta,
  // so expm1(gain) / a^2 must be one positive constant for every a (it is
  // Sigma_ii: the determinant lemma).
  for (const Index n : {2, 3, 10, 100}) {
    const Prior p = random_prior(n, 40 + static_cast<std::uint64_t>(n));
    Eigen::VectorXd work(n);
    for (Index i = 0; i < n; i += (n > 10 ? 9 : 1)) {
      const double reference = std::expm1(naive_gain_unary(cview(p.r), i, 1.0, view(work)));
      CHECK(reference > 0.0);
      for (const double a : {0.05, 0.3, 2.0, 9.0}) {
        const double gamma_over_eta = std::expm1(naive_gain_unary(cview(p.r), i, a, view(work))) / (a * a);
        CHECK(gamma_over_eta == doctest::Approx(reference).epsilon(1e-9));
      }
      CHECK(reference == doctest::Approx(p.sigma_diag(i)).epsilon(1e-9));
    }
  }
}

TEST_CASE("Lemma B: |Lambda_c^+| = alpha/beta [eta + n a^2 gamma_c,n]") {
  // Measuring state 1 (index 0): gamma_{c,n} = Sigma_11 eta_n. alpha and beta
  // come from R's diagonal and diag(Sigma) by the supplement's definitions; the
  // left side is the product of Lambda_c^+'s diagonal.
  for (const Index n : {2, 3, 10, 100}) {
    const Prior p = random_prior(n, 70 + static_cast<std::uint64_t>(n));
    Eigen::VectorXd weights = Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n));
    Eigen::VectorXd gains(n);
    const double log_eta = log_det_information(cview(p.r));
    const double log_ab = log_alpha_over_beta(p.r, p.sigma_diag);
    for (const double a : {0.1, 1.0, 5.0}) {
      const double log_det_c = score_conservative(cview(p.sigma_diag), cview(weights), a, view(gains));
      const double left = log_det_c + gains(0);
      const double right = log_ab + log_eta + std::log1p(static_cast<double>(n) * a * a * p.sigma_diag(0));
      CHECK(left == doctest::Approx(right).epsilon(1e-10));
    }
  }
}

TEST_CASE("the supplement's conjecture |Lambda_c^+| = alpha/beta [n |Lambda^+| - (n-1) eta], n up to 200") {
  // |Lambda^+| comes from the Givens rotations (the original), |Lambda_c^+| from
  // diag(Sigma) by the recursions: two independent computations. In logs,
  // n |Lambda^+| - (n-1) eta = eta (1 + n expm1(gain)). Checked for every
  // candidate state, not only the first.
  for (const Index n : {2, 3, 4, 10, 50, 120, 200}) {
    const Prior p = random_prior(n, 900 + static_cast<std::uint64_t>(n));
    const double a = 1.0 / std::sqrt(0.1);
    Eigen::VectorXd weights = Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n));
    Eigen::VectorXd naive(n), conservative(n), work(n);
    score_naive(cview(p.r), a, view(work), view(naive));
    const double log_det_c = score_conservative(cview(p.sigma_diag), cview(weights), a, view(conservative));
    const double log_eta = log_det_information(cview(p.r));
    const double log_ab = log_alpha_over_beta(p.r, p.sigma_diag);
    double worst = 0.0;
    for (Index i = 0; i < n; ++i) {
      const double left = log_det_c + conservative(i);
      const double right = log_ab + log_eta + std::log1p(static_cast<double>(n) * std::expm1(naive(i)));
      worst = std::max(worst, std::abs(left - right) / std::max(1.0, std::abs(left)));
    }
    INFO("n = " << n);
    CHECK(worst < 1e-10);
  }
}

TEST_CASE("naive, exact and the slow cross-check agree in value; all three rank alike") {
  for (const Index n : {9, 100}) {
    const Prior p = random_prior(n, 5 + static_cast<std::uint64_t>(n));
    const double a = 1.0 / std::sqrt(0.2);
    const double log_eta = log_det_information(cview(p.r));
    Eigen::VectorXd weights = Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n));
    Eigen::VectorXd naive(n), exact(n), conservative(n), work(n);
    {
      AllocationGuard guard;
      score_naive(cview(p.r), a, view(work), view(naive));
      score_exact(cview(p.sigma_diag), a, view(exact));
      (void)score_conservative(cview(p.sigma_diag), cview(weights), a, view(conservative));
      CHECK(guard.allocations() == 0);
    }
    for (Index i = 0; i < n; ++i) {
      CHECK(naive(i) == doctest::Approx(exact(i)).epsilon(1e-10));
      CHECK(log_eta + naive(i) == doctest::Approx(cross_check_log_det(p.r, i, a)).epsilon(1e-10));
    }
    CHECK(ranking(naive) == ranking(exact));
    CHECK(ranking(conservative) == ranking(exact));
  }
}

TEST_CASE("documented case: non-uniform weights change the conservative ranking") {
  // Weights w_i proportional to Sigma_ii^2 (normalised to sum 1, so Lambda_c is
  // still conservative) turn the conservative gain log(1 + a^2 Sigma_ii / w_i)
  // into a decreasing function of Sigma_ii: the conservative space now prefers
  // the cell the exact objective likes least.
  const Index n = 100;
  const Prior p = random_prior(n, 314);
  const double a = 1.0 / std::sqrt(0.1);
  Eigen::VectorXd weights = p.sigma_diag.cwiseAbs2();
  weights /= weights.sum();
  Eigen::VectorXd exact(n), conservative(n);
  score_exact(cview(p.sigma_diag), a, view(exact));
  (void)score_conservative(cview(p.sigma_diag), cview(weights), a, view(conservative));
  const std::vector<Index> exact_order = ranking(exact);
  const std::vector<Index> conservative_order = ranking(conservative);
  CHECK(conservative_order.front() == exact_order.back());
  CHECK(conservative_order.back() == exact_order.front());

  // The smallest case, by hand: uncorrelated variances 1 and 2, weights 0.9 and 0.1.
  // Exact gains log(1 + a^2) < log(1 + 2 a^2): cell 1. Conservative:
  // log(1 + a^2 / 0.9) < log(1 + 20 a^2): still cell 1. With weights 0.1 and 0.9:
  // log(1 + 10 a^2) > log(1 + 2.2 a^2): cell 0, against the exact choice.
  Eigen::VectorXd variances(2), w(2), g(2), e(2);
  variances << 1.0, 2.0;
  w << 0.1, 0.9;
  score_exact(cview(variances), 1.0, view(e));
  (void)score_conservative(cview(variances), cview(w), 1.0, view(g));
  CHECK(e(1) > e(0));
  CHECK(g(0) > g(1));
}

TEST_CASE("documented case: a pairwise measurement sees correlation that the conservative space drops") {
  // x0 and x1 strongly correlated (0.9), x2 independent with variance 0.8.
  // Relative measurement z = x_i - x_j: the exact gain uses
  // Var(x_i - x_j) = Sigma_ii + Sigma_jj - 2 Sigma_ij: (0,1) -> 0.2, (0,2) -> 1.8.
  // Conservative, w = 1/3: 3 (Sigma_ii + Sigma_jj): (0,1) -> 6, (0,2) -> 5.4.
  // So exact picks (0,2) and conservative picks (0,1), the least informative pair.
  DenseMatrix sigma(3, 3);
  sigma << 1.0, 0.9, 0.0,  //
      0.9, 1.0, 0.0,       //
      0.0, 0.0, 0.8;
  const RowMajorMatrix r = sqrt_information_of(sigma.inverse());
  Eigen::VectorXd weights = Eigen::VectorXd::Constant(3, 1.0 / 3.0);
  Eigen::VectorXd diag = sigma.diagonal();
  Eigen::VectorXd work(3);
  const double a = 1.0;
  const double exact01 = pairwise_gain_exact(cview(r), 0, 1, a, view(work));
  const double exact02 = pairwise_gain_exact(cview(r), 0, 2, a, view(work));
  const double exact12 = pairwise_gain_exact(cview(r), 1, 2, a, view(work));
  CHECK(exact01 == doctest::Approx(std::log1p(0.2)));
  CHECK(exact02 == doctest::Approx(std::log1p(1.8)));
  CHECK(exact12 == doctest::Approx(std::log1p(1.8)));
  const double cons01 = pairwise_gain_conservative(cview(diag), cview(weights), 0, 1, a);
  const double cons02 = pairwise_gain_conservative(cview(diag), cview(weights), 0, 2, a);
  CHECK(cons01 == doctest::Approx(std::log1p(6.0)));
  CHECK(cons02 == doctest::Approx(std::log1p(5.4)));
  CHECK(exact02 > exact01);
  CHECK(cons01 > cons02);
}
