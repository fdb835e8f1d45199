#pragma once
// Views of the information-space data (docs/algorithm.md section 9). Every routine in
// sextant/infospace works on Eigen::Map views over storage the caller owns, so
// that the same code serves a fixed-size workspace for small grids and one block
// allocated once by the host for large ones (n = 1600: R alone is 20 MB). Row-major
// throughout: the Givens rotations, the triangular solves and the covariance
// recursions all walk rows of R, which are then contiguous.
#include <Eigen/Core>
#include <cstdint>

namespace sextant::infospace {

using Index = Eigen::Index;
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using MatrixView = Eigen::Map<RowMajorMatrix>;
using ConstMatrixView = Eigen::Map<const RowMajorMatrix>;
using VectorView = Eigen::Map<Eigen::VectorXd>;
using ConstVectorView = Eigen::Map<const Eigen::VectorXd>;

inline ConstMatrixView as_const(const MatrixView& m) { return ConstMatrixView(m.data(), m.rows(), m.cols()); }
inline ConstVectorView as_const(const VectorView& v) { return ConstVectorView(v.data(), v.size()); }

// How every candidate unary measurement is scored (the command line's --method).
enum class Method : std::uint8_t {
  naive,         // the paper's original: Givens rotations of [R; a e_i^T], O(n^2) per candidate
  conservative,  // the paper's: Lambda_c = diag(w_i / Sigma_ii), O(1) per candidate
  exact,         // determinant lemma: |Lambda^+| = |Lambda| (1 + a^2 Sigma_ii), O(1) per candidate
};

constexpr const char* to_string(Method m) {
  switch (m) {
    case Method::naive: return "naive";
    case Method::conservative: return "conservative";
    case Method::exact: return "exact";
  }
  return "unknown";
}

}  // namespace sextant::infospace
