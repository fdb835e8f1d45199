#pragma once
// Prior covariances for `sextant deploy` on an N x N grid of cells
// (cell c = row * N + col): a random symmetric positive definite matrix (as in
// the supplement's example), a smooth field (squared-exponential kernel), or a
// CSV file. Host code: these allocate and may throw (InputError for bad files).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sextant/infospace/types.hpp"

namespace sextant::io {

// Limits of a prior CSV file (docs/deploy.md), so that a hostile or mistyped
// file fails with a message instead of exhausting memory or time. A grid of
// 50 x 50 (sextant deploy's largest) written with 17 significant digits
// takes about 65 KB per line and 160 MB in all.
// The file itself: 2^28 bytes = 256 MiB.
inline constexpr std::size_t kMaxPriorFileBytes = std::size_t{1} << 28;
// One line, comments and blank lines included: 2^20 bytes = 1 MiB.
inline constexpr std::size_t kMaxPriorLineBytes = std::size_t{1} << 20;
// One number, after trimming spaces: 64 characters.
inline constexpr std::size_t kMaxPriorFieldBytes = 64;

struct DeployPrior {
  infospace::RowMajorMatrix covariance;  // n x n, n = grid * grid
  std::string description;               // for the text output: "random (seed 1)", "file x.csv", ...
  std::string path;                      // the file it came from, empty when generated
  std::vector<int> row_lines;            // row_lines[i]: the file line of row i (files only)
};

// Sigma = B B^T / n + shift I, B an n x n matrix of standard normals drawn from
// the seeded counter-based generator (Purpose::problem): symmetric positive
// definite with variances near 1 + shift.
DeployPrior make_random_prior(int grid, std::uint64_t seed, double shift = 0.1);

// Sigma_cd = s_c s_d exp(-|p_c - p_d|^2 / (2 l^2)) + nugget delta_cd, positions
// p_c the cell centres in cell units. The amplitude s_c = 0.6 + bump(p_c) varies
// smoothly (one Gaussian bump of width N / 3 at a seeded position), so that the
// variance field has structure to deploy against; nugget > 0 keeps the matrix
// numerically positive definite however long the length scale.
DeployPrior make_smooth_prior(int grid, double length_scale, double nugget, std::uint64_t seed);

// Reads an n x n covariance, n = grid * grid, from CSV: one row per line, comma
// separated numbers; blank lines and lines starting with '#' are skipped.
// Checks the shape, every number, the diagonal (positive) and symmetry
// (|S_ij - S_ji| <= 1e-9 max(|S_ij|, |S_ji|)); positive definiteness is checked
// when the prior is factorised (check_and_factorise in deploy_session.hpp).
// Throws cli::InputError "FILE:LINE: row i, column j: expected ...".
DeployPrior read_prior_csv(const std::string& path, int grid);
// The same on text already in memory; `path` names it in messages.
DeployPrior parse_prior_csv(std::string_view csv, const std::string& path, int grid);

}  // namespace sextant::io
