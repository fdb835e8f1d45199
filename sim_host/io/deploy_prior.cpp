#include "io/deploy_prior.hpp"

#include <Eigen/Core>
#include <charconv>
#include <cmath>
#include <sstream>

#include "io/input_error.hpp"
#include "io/text_file.hpp"
#include "sextant/base/random.hpp"

namespace sextant::io {

using infospace::Index;
using infospace::RowMajorMatrix;

DeployPrior make_random_prior(int grid, std::uint64_t seed, double shift) {
  const Index n = static_cast<Index>(grid) * grid;
  const RandomStream stream(seed, 0xDE9107u, Purpose::problem);
  Eigen::MatrixXd b(n, n);
  for (Index i = 0; i < n; ++i) {
    for (Index j = 0; j < n; ++j) b(i, j) = stream.normal(static_cast<std::uint32_t>(i * n + j));
  }
  Eigen::MatrixXd sigma = Eigen::MatrixXd::Zero(n, n);
  sigma.selfadjointView<Eigen::Lower>().rankUpdate(b, 1.0 / static_cast<double>(n));
  sigma.triangularView<Eigen::StrictlyUpper>() = sigma.transpose();
  sigma.diagonal().array() += shift;
  DeployPrior prior;
  prior.covariance = sigma;
  std::ostringstream text;
  text << "random SPD (B B^T / n + " << shift << " I, seed " << seed << ")";
  prior.description = text.str();
  return prior;
}

DeployPrior make_smooth_prior(int grid, double length_scale, double nugget, std::uint64_t seed) {
  const Index n = static_cast<Index>(grid) * grid;
  const RandomStream stream(seed, 0x5300711u, Purpose::problem);
  const double bump_x = stream.uniform(0) * grid, bump_y = stream.uniform(1) * grid;
  const double bump_width = grid / 3.0;
  Eigen::VectorXd amplitude(n);
  for (Index c = 0; c < n; ++c) {
    const Index row = c / grid;  // integer division: the cell's row
    const double x = static_cast<double>(c % grid) + 0.5 - bump_x, y = static_cast<double>(row) + 0.5 - bump_y;
    amplitude(c) = 0.6 + std::exp(-(x * x + y * y) / (2.0 * bump_width * bump_width));
  }
  RowMajorMatrix sigma(n, n);
  const double inv_two_l2 = 1.0 / (2.0 * length_scale * length_scale);
  for (Index c = 0; c < n; ++c) {
    for (Index d = 0; d < n; ++d) {
      const Index row_c = c / grid, row_d = d / grid;  // integer division: the cells' rows
      const double dx = static_cast<double>(c % grid - d % grid), dy = static_cast<double>(row_c - row_d);
      sigma(c, d) = amplitude(c) * amplitude(d) * std::exp(-(dx * dx + dy * dy) * inv_two_l2);
    }
    sigma(c, c) += nugget;
  }
  DeployPrior prior;
  prior.covariance = std::move(sigma);
  std::ostringstream text;
  text << "smooth (squared-exponential, length scale " << length_scale << ", nugget " << nugget << ", seed " << seed
       << ")";
  prior.description = text.str();
  return prior;
}

namespace {

std::string trim(std::string_view s) {
  std::size_t begin = 0, end = s.size();
  while (begin < end && (s[begin] == ' ' || s[begin] == '\t' || s[begin] == '\r')) ++begin;
  while (end > begin && (s[end - 1] == ' ' || s[end - 1] == '\t' || s[end - 1] == '\r')) --end;
  return std::string(s.substr(begin, end - begin));
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  // Line 0: the problem is the file as a whole (missing, or too short).
  throw cli::InputError(line > 0 ? path + ":" + std::to_string(line) + ": " + what : path + ": " + what);
}

std::string field_name(Index row, Index column) {
  return "row " + std::to_string(row) + ", column " + std::to_string(column);
}

}  // namespace

DeployPrior parse_prior_csv(std::string_view csv, const std::string& path, int grid) {
  if (csv.size() > kMaxPriorFileBytes) {
    throw cli::InputError(too_large_message(path, kMaxPriorFileBytes, std::to_string(csv.size())));
  }
  const Index n = static_cast<Index>(grid) * grid;
  DeployPrior prior;
  prior.path = path;
  prior.covariance.resize(n, n);
  int line_number = 0;
  Index row = 0;
  for (std::size_t pos = 0; pos < csv.size();) {
    // One line, as std::getline would split it: up to '\n' or the end.
    std::size_t eol = csv.find('\n', pos);
    if (eol == std::string_view::npos) eol = csv.size();
    const std::string_view text = csv.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_number;
    if (text.size() > kMaxPriorLineBytes) {
      fail(path, line_number,
           "line: expected at most " + std::to_string(kMaxPriorLineBytes) + " bytes per line, got " +
               std::to_string(text.size()));
    }
    const std::string line = trim(text);
    if (line.empty() || line[0] == '#') continue;
    if (row == n) {
      fail(path, line_number,
           "rows: expected " + std::to_string(n) + " rows (grid " + std::to_string(grid) + " x " +
               std::to_string(grid) + "), found more");
    }
    Index column = 0;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      const std::string field =
          trim(std::string_view(line).substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (column == n) {
        fail(path, line_number,
             "row " + std::to_string(row) + ": expected " + std::to_string(n) + " comma-separated numbers, found more");
      }
      if (field.size() > kMaxPriorFieldBytes) {
        fail(path, line_number,
             field_name(row, column) + ": expected a number of at most " + std::to_string(kMaxPriorFieldBytes) +
                 " characters, got " + std::to_string(field.size()) + " starting '" + field.substr(0, 20) + "...'");
      }
      double value = 0.0;
      const char* first = field.data();
      const char* last = field.data() + field.size();
      const auto [end, error] = std::from_chars(first, last, value);
      if (field.empty() || error != std::errc() || end != last || !std::isfinite(value)) {
        fail(path, line_number, field_name(row, column) + ": expected a finite number, got '" + field + "'");
      }
      prior.covariance(row, column) = value;
      ++column;
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (column != n) {
      fail(path, line_number,
           "row " + std::to_string(row) + ": expected " + std::to_string(n) + " comma-separated numbers, found " +
               std::to_string(column));
    }
    prior.row_lines.push_back(line_number);
    ++row;
  }
  if (row != n) {
    fail(path, line_number,
         "rows: expected " + std::to_string(n) + " rows (grid " + std::to_string(grid) + " x " + std::to_string(grid) +
             "), found " + std::to_string(row));
  }
  const auto line_of = [&](Index i) { return prior.row_lines[static_cast<std::size_t>(i)]; };
  for (Index i = 0; i < n; ++i) {
    if (!(prior.covariance(i, i) > 0.0)) {
      fail(path, line_of(i),
           field_name(i, i) + ": expected a positive variance on the diagonal, got " +
               std::to_string(prior.covariance(i, i)));
    }
    for (Index j = i + 1; j < n; ++j) {
      const double upper = prior.covariance(i, j), lower = prior.covariance(j, i);
      if (std::abs(upper - lower) > 1e-9 * std::max(std::abs(upper), std::abs(lower))) {
        std::ostringstream message;
        message.precision(17);
        message << field_name(i, j) << ": expected a symmetric matrix, got " << upper << " here but " << lower
                << " at row " << j << ", column " << i << " (line " << line_of(j) << ")";
        fail(path, line_of(i), message.str());
      }
    }
  }
  prior.description = "file " + path;
  return prior;
}

DeployPrior read_prior_csv(const std::string& path, int grid) {
  return parse_prior_csv(read_text_file(path, kMaxPriorFileBytes), path, grid);
}

}  // namespace sextant::io
