#pragma once
// Helpers shared by the test_infospace_* suites: seeded random priors and the
// explicit (slow, allocating) references the fast routines are checked against.
// Everything here runs outside the allocation guards.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <vector>

#include "sextant/base/random.hpp"
#include "sextant/infospace/types.hpp"

namespace sextant::infospace::test {

using DenseMatrix = Eigen::MatrixXd;

// A random symmetric positive definite matrix B B^T / n + shift I with standard
// normal B, drawn from the counter-based generator (reproducible).
inline DenseMatrix random_spd(Index n, std::uint64_t seed, double shift = 0.1) {
  const RandomStream stream(seed, 0x5EEDu, Purpose::problem);
  DenseMatrix b(n, n);
  for (Index i = 0; i < n; ++i) {
    for (Index j = 0; j < n; ++j) b(i, j) = stream.normal(static_cast<std::uint32_t>(i * n + j));
  }
  DenseMatrix s = (b * b.transpose()) / static_cast<double>(n);
  s.diagonal().array() += shift;
  return s;
}

// Upper-triangular R with R^T R = lambda (Eigen's Cholesky, the reference).
inline RowMajorMatrix sqrt_information_of(const DenseMatrix& lambda) {
  const Eigen::LLT<DenseMatrix> llt(lambda);
  return RowMajorMatrix(llt.matrixU());
}

inline double log_det_spd(const DenseMatrix& m) {
  const Eigen::LLT<DenseMatrix> llt(m);
  return 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
}

inline MatrixView view(RowMajorMatrix& m) { return MatrixView(m.data(), m.rows(), m.cols()); }
inline ConstMatrixView cview(const RowMajorMatrix& m) { return ConstMatrixView(m.data(), m.rows(), m.cols()); }
inline VectorView view(Eigen::VectorXd& v) { return VectorView(v.data(), v.size()); }
inline ConstVectorView cview(const Eigen::VectorXd& v) { return ConstVectorView(v.data(), v.size()); }

// Sorted candidate order by decreasing gain (ties: lower index first).
inline std::vector<Index> ranking(const Eigen::VectorXd& gains) {
  std::vector<Index> order(static_cast<std::size_t>(gains.size()));
  for (Index i = 0; i < gains.size(); ++i) order[static_cast<std::size_t>(i)] = i;
  std::stable_sort(order.begin(), order.end(), [&](Index x, Index y) { return gains(x) > gains(y); });
  return order;
}

}  // namespace sextant::infospace::test
