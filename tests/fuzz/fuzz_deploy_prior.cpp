// libFuzzer target for the prior covariance CSV reader
// (sim_host/io/deploy_prior.cpp). The grid side comes from the input: the
// smallest N whose N*N cells hold one row per data line (at most 8), so
// well-formed files of any small grid get past the shape checks. Any input
// must either be refused with cli::InputError (the reader's documented error,
// exit code 3 in the CLI) or give an N*N x N*N matrix with a positive
// diagonal, symmetric within the documented tolerance, and one file line per
// row. Any other exception escapes and is reported by libFuzzer; crashes,
// hangs, leaks and sanitizer reports are bugs too. Replayed over
// tests/fuzz/corpus/deploy_prior by the host test host_fuzz_replay_deploy_prior.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "io/deploy_prior.hpp"
#include "io/input_error.hpp"

namespace {

void require(bool condition) {
  if (!condition) std::abort();
}

// Lines that are neither blank nor comments (roughly: the reader trims
// spaces, tabs and '\r' first).
std::size_t data_lines(std::string_view text) {
  std::size_t count = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first != std::string_view::npos && line[first] != '#') ++count;
    pos = end + 1;
  }
  return count;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::size_t rows = data_lines(text);
  int grid = 1;
  while (grid < 8 && static_cast<std::size_t>(grid * grid) < rows) ++grid;
  sextant::io::DeployPrior prior;
  try {
    prior = sextant::io::parse_prior_csv(text, "fuzz.csv", grid);
  } catch (const sextant::cli::InputError&) {
    return 0;
  }
  const auto n = static_cast<sextant::infospace::Index>(grid) * grid;
  require(prior.covariance.rows() == n && prior.covariance.cols() == n);
  require(prior.row_lines.size() == static_cast<std::size_t>(n));
  require(std::is_sorted(prior.row_lines.begin(), prior.row_lines.end()));
  for (sextant::infospace::Index i = 0; i < n; ++i) {
    require(prior.covariance(i, i) > 0.0 && std::isfinite(prior.covariance(i, i)));
    for (sextant::infospace::Index j = 0; j < n; ++j) {
      const double a = prior.covariance(i, j), b = prior.covariance(j, i);
      require(std::isfinite(a) && std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)));
    }
  }
  return 0;
}
