#pragma once
// Greedy deployment of k unary sensors (docs/algorithm.md section 9; the supplement's
// sensor-deployment example). Each decision scores every free cell by the chosen
// method, takes the best, then updates the original information by a Givens
// rotation (O(n^2)) and, for the methods that read diag(Sigma), keeps it current
// by the rank-one downdate (O(n^2)). Runs on a DeployWorkspace: views of buffers
// the caller owns (a FixedDeployStorage for small grids, one host allocation
// for large ones); the loop itself never allocates.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "sextant/base/status.hpp"
#include "sextant/infospace/types.hpp"

namespace sextant::infospace {

// Candidates whose gains lie within this relative distance of the best are tied,
// and the lowest cell index wins. Rounding alone (about 1e-15 relative for the
// O(1) scores, n * 1e-16 for the rotations) never separates two cells whose
// variances are equal in exact arithmetic, e.g. the mirror cells of a symmetric
// prior, so all three methods break such ties alike.
inline constexpr double kTieTolerance = 1e-9;

class DeployWorkspace {
 public:
  DeployWorkspace() = default;
  // Views over separate buffers, each of the size its accessor says.
  DeployWorkspace(Index n, double* r, double* scratch, double* sigma_diag, double* weights, double* gains, double* work,
                  Index* gather, std::uint8_t* taken)
      : n_(n),
        r_(r),
        scratch_(scratch),
        sigma_diag_(sigma_diag),
        weights_(weights),
        gains_(gains),
        work_(work),
        gather_(gather),
        taken_(taken) {}

  // Doubles and indices a workspace for n cells needs, for bind().
  static constexpr std::size_t doubles_needed(Index n) { return static_cast<std::size_t>(2 * n * n + 4 * n); }
  static constexpr std::size_t indices_needed(Index n) { return static_cast<std::size_t>(n); }
  static constexpr std::size_t flags_needed(Index n) { return static_cast<std::size_t>(n); }

  // Carves a workspace for n cells out of three caller-owned blocks. Fails with
  // capacity_exceeded when a block is too small, invalid_argument when n < 1.
  static Result<DeployWorkspace> bind(Index n, std::span<double> doubles, std::span<Index> indices,
                                      std::span<std::uint8_t> flags);

  Index n() const { return n_; }
  MatrixView r() const { return MatrixView(r_, n_, n_); }              // square-root information, upper
  MatrixView scratch() const { return MatrixView(scratch_, n_, n_); }  // Sigma entries during set-up
  VectorView sigma_diag() const { return VectorView(sigma_diag_, n_); }
  VectorView weights() const { return VectorView(weights_, n_); }  // conservative weights, sum 1
  VectorView gains() const { return VectorView(gains_, n_); }      // last decision's scores
  VectorView work() const { return VectorView(work_, n_); }
  std::span<Index> gather() const { return {gather_, static_cast<std::size_t>(n_)}; }
  std::span<std::uint8_t> taken() const { return {taken_, static_cast<std::size_t>(n_)}; }

 private:
  Index n_ = 0;
  double* r_ = nullptr;
  double* scratch_ = nullptr;
  double* sigma_diag_ = nullptr;
  double* weights_ = nullptr;
  double* gains_ = nullptr;
  double* work_ = nullptr;
  Index* gather_ = nullptr;
  std::uint8_t* taken_ = nullptr;
};

// Storage for small grids: fixed-size Eigen types, no allocation anywhere.
// Cells = N * N; Eigen caps a fixed-size object at 128 KiB, so Cells <= 128.
template <int Cells>
struct FixedDeployStorage {
  static_assert(Cells >= 1 && Cells <= 128, "larger grids use caller-provided storage (DeployWorkspace::bind)");
  Eigen::Matrix<double, Cells, Cells, Eigen::RowMajor> r;
  Eigen::Matrix<double, Cells, Cells, Eigen::RowMajor> scratch;
  Eigen::Matrix<double, Cells, 1> sigma_diag, weights, gains, work;
  std::array<Index, Cells> gather{};
  std::array<std::uint8_t, Cells> taken{};

  DeployWorkspace view() {
    return DeployWorkspace(Cells, r.data(), scratch.data(), sigma_diag.data(), weights.data(), gains.data(),
                           work.data(), gather.data(), taken.data());
  }
};

// w_i = 1 / n, the supplement's choice.
void set_uniform_weights(const DeployWorkspace& ws);

// How diag(Sigma) is recovered from R at set-up.
enum class Recursion : std::uint8_t { dense, sparse };

// Set-up once the workspace's r() holds the prior: diag(Sigma) by the recursions
// (scratch() is overwritten) and no cell taken yet.
Status prepare_marginals(const DeployWorkspace& ws, Recursion recursion);

// One greedy decision.
struct Decision {
  Index cell = -1;
  double gain = 0.0;           // the chosen cell's gain in the method's objective
  double log_det_after = 0.0;  // log|Lambda| after the measurement (the original information)
};

// The free cell with the largest gain (ties within kTieTolerance: lowest index),
// or -1 when none is free.
Index pick_best(VectorView gains, std::span<const std::uint8_t> taken);

// k = out.size() decisions with unary measurements of whitened entry a
// (a^2 = 1 / noise variance). Needs prepare_marginals() first for conservative
// and exact. Updates r(), sigma_diag() (not for naive), taken() and gains().
// invalid_argument: k larger than the free cells, a not positive, R invalid;
// numerical_failure: a variance became non-positive.
Status greedy_deploy(const DeployWorkspace& ws, Method method, double a, std::span<Decision> out);

}  // namespace sextant::infospace
