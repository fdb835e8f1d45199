// The greedy deployment loop: identical decisions for the three methods, the
// final information against a from-scratch factorisation, and no heap in the
// loop, with fixed-size storage (small grid) and caller-provided storage.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <vector>

#include "alloc_guard.hpp"
#include "sextant/infospace/greedy_deploy.hpp"
#include "sextant/infospace/marginals.hpp"
#include "sextant/infospace/sqrt_information.hpp"
#include "test_infospace_support.hpp"

using namespace sextant::infospace;
using namespace sextant::infospace::test;
using sextant::Status;
using sextant::test::AllocationGuard;

namespace {

constexpr int kCells = 100;                // the supplement's 10 x 10 grid
FixedDeployStorage<kCells> fixed_storage;  // static: 160 KB of matrices, never on the stack

// Loads the prior covariance into the workspace (through the core's own
// factorisation) and recovers diag(Sigma).
void load_prior(const DeployWorkspace& ws, const DenseMatrix& covariance) {
  const Index n = ws.n();
  ws.scratch() = covariance;
  REQUIRE(information_from_covariance(ws.scratch(), ws.r()).status == Status::ok);
  set_uniform_weights(ws);
  REQUIRE(prepare_marginals(ws, Recursion::dense) == Status::ok);
  CHECK(ws.sigma_diag().size() == n);
}

}  // namespace

TEST_CASE("greedy: naive, conservative and exact take identical decisions (10 x 10, k = 10)") {
  const DenseMatrix covariance = random_spd(kCells, 2016);
  const double a = 1.0 / std::sqrt(0.1);
  const DeployWorkspace ws = fixed_storage.view();
  std::array<std::array<Decision, 10>, 3> decisions{};
  const Method methods[3] = {Method::naive, Method::conservative, Method::exact};
  for (int m = 0; m < 3; ++m) {
    load_prior(ws, covariance);
    CHECK((ws.sigma_diag() - covariance.diagonal()).cwiseAbs().maxCoeff() < 1e-10);
    AllocationGuard guard;
    const Status status = greedy_deploy(ws, methods[m], a, decisions[static_cast<std::size_t>(m)]);
    CHECK(guard.allocations() == 0);
    REQUIRE(status == Status::ok);
  }
  for (std::size_t t = 0; t < 10; ++t) {
    CHECK(decisions[0][t].cell == decisions[2][t].cell);
    CHECK(decisions[1][t].cell == decisions[2][t].cell);
    CHECK(decisions[0][t].gain == doctest::Approx(decisions[2][t].gain).epsilon(1e-9));
    CHECK(decisions[0][t].log_det_after == doctest::Approx(decisions[2][t].log_det_after).epsilon(1e-10));
  }
  // No cell twice.
  for (std::size_t t = 0; t < 10; ++t) {
    for (std::size_t u = t + 1; u < 10; ++u) CHECK(decisions[2][t].cell != decisions[2][u].cell);
  }
  // The greedy choice is the free cell of largest current variance: check the
  // first one against the prior directly.
  Index first = 0;
  for (Index i = 1; i < kCells; ++i) {
    if (covariance(i, i) > covariance(first, first)) first = i;
  }
  CHECK(decisions[2][0].cell == first);

  // The final information equals Lambda + a^2 sum e_c e_c^T factorised from
  // scratch, and the downdated diag(Sigma) equals its inverse's diagonal.
  DenseMatrix lambda_plus = covariance.inverse();
  for (const Decision& d : decisions[2]) lambda_plus(d.cell, d.cell) += a * a;
  const DenseMatrix r_final = DenseMatrix(ws.r());
  CHECK((DenseMatrix(r_final.transpose() * r_final) - lambda_plus).cwiseAbs().maxCoeff() < 1e-8);
  CHECK((Eigen::VectorXd(ws.sigma_diag()) - lambda_plus.inverse().diagonal()).cwiseAbs().maxCoeff() < 1e-10);
  CHECK(decisions[2][9].log_det_after == doctest::Approx(log_det_spd(lambda_plus)).epsilon(1e-10));
}

TEST_CASE("greedy on caller-provided storage (12 x 12): set-up and loop allocate nothing") {
  // Past FixedDeployStorage's limit of 128 cells; kept small enough for the
  // bare-metal target's 4 MiB of RAM (these suites also run there).
  const Index n = 144;
  std::vector<double> doubles(DeployWorkspace::doubles_needed(n));
  std::vector<Index> indices(DeployWorkspace::indices_needed(n));
  std::vector<std::uint8_t> flags(DeployWorkspace::flags_needed(n));
  const auto bound = DeployWorkspace::bind(n, doubles, indices, flags);
  REQUIRE(bound.ok());
  const DeployWorkspace ws = bound.value;
  const DenseMatrix covariance = random_spd(n, 77);
  std::array<Decision, 10> exact{}, conservative{};
  {
    ws.scratch() = covariance;  // the copy is the host's job, outside the guard
    AllocationGuard guard;
    CHECK(information_from_covariance(ws.scratch(), ws.r()).status == Status::ok);
    set_uniform_weights(ws);
    CHECK(prepare_marginals(ws, Recursion::dense) == Status::ok);
    CHECK(greedy_deploy(ws, Method::exact, 2.0, exact) == Status::ok);
    CHECK(guard.allocations() == 0);
  }
  load_prior(ws, covariance);
  {
    AllocationGuard guard;
    CHECK(greedy_deploy(ws, Method::conservative, 2.0, conservative) == Status::ok);
    CHECK(guard.allocations() == 0);
  }
  for (std::size_t t = 0; t < exact.size(); ++t) CHECK(exact[t].cell == conservative[t].cell);
}

TEST_CASE("greedy: sparse and dense set-up give the same decisions") {
  const DeployWorkspace ws = fixed_storage.view();
  const DenseMatrix covariance = random_spd(kCells, 99);
  std::array<Decision, 5> dense{}, sparse{};
  load_prior(ws, covariance);
  REQUIRE(greedy_deploy(ws, Method::exact, 3.0, dense) == Status::ok);
  ws.scratch() = covariance;
  REQUIRE(information_from_covariance(ws.scratch(), ws.r()).status == Status::ok);
  REQUIRE(prepare_marginals(ws, Recursion::sparse) == Status::ok);
  REQUIRE(greedy_deploy(ws, Method::exact, 3.0, sparse) == Status::ok);
  for (std::size_t t = 0; t < dense.size(); ++t) CHECK(dense[t].cell == sparse[t].cell);
}

TEST_CASE("greedy: ties go to the lowest cell for every method") {
  // Identity prior: every cell has variance 1, so every decision is a tie.
  const DeployWorkspace ws = fixed_storage.view();
  const DenseMatrix covariance = DenseMatrix::Identity(kCells, kCells);
  for (const Method m : {Method::naive, Method::conservative, Method::exact}) {
    load_prior(ws, covariance);
    std::array<Decision, 4> out{};
    REQUIRE(greedy_deploy(ws, m, 1.0, out) == Status::ok);
    for (std::size_t t = 0; t < out.size(); ++t) CHECK(out[t].cell == static_cast<Index>(t));
  }
}

TEST_CASE("greedy rejects bad arguments") {
  const DeployWorkspace ws = fixed_storage.view();
  load_prior(ws, random_spd(kCells, 1));
  std::array<Decision, 1> one{};
  CHECK(greedy_deploy(ws, Method::exact, 0.0, one) == Status::invalid_argument);
  CHECK(greedy_deploy(ws, Method::exact, -1.0, one) == Status::invalid_argument);
  CHECK(greedy_deploy(ws, Method::exact, std::nan(""), one) == Status::invalid_argument);
  std::vector<Decision> too_many(kCells + 1);
  CHECK(greedy_deploy(ws, Method::exact, 1.0, too_many) == Status::invalid_argument);
  std::vector<Decision> all(kCells);
  CHECK(greedy_deploy(ws, Method::exact, 1.0, all) == Status::ok);                // every cell, once
  CHECK(greedy_deploy(ws, Method::exact, 1.0, one) == Status::invalid_argument);  // none left

  std::vector<double> small(10);
  std::vector<Index> indices(4);
  std::vector<std::uint8_t> flags(4);
  CHECK(DeployWorkspace::bind(4, small, indices, flags).status == sextant::Status::capacity_exceeded);
  CHECK(DeployWorkspace::bind(0, small, indices, flags).status == sextant::Status::invalid_argument);
}
