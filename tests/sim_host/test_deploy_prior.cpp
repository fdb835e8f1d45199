// Priors for `sextant deploy`: the CSV reader's checks (shape, numbers,
// diagonal, symmetry) with file:line messages, positive definiteness checked at
// factorisation, and the generated priors.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_common.hpp"
#include "io/deploy_prior.hpp"
#include "io/deploy_session.hpp"

using sextant::cli::InputError;
namespace io = sextant::io;

namespace {

std::string write_temp(const std::string& name, const std::string& content) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / ("sextant_test_deploy_" + name);
  std::ofstream(path) << content;
  return path.string();
}

// The message of the InputError that `body` throws ("" if none).
template <typename F>
std::string input_error(F&& body) {
  try {
    body();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("CSV prior: a valid 2 x 2 grid (n = 4) with comments and blank lines") {
  const std::string path = write_temp("ok.csv",
                                      "# covariance of 4 cells\n"
                                      "2, 0.5, 0, 0\n"
                                      "\n"
                                      "0.5, 2, 0, 0\n"
                                      "0,0,1,0.25\n"
                                      "0,0,0.25,1e0\n");
  const io::DeployPrior prior = io::read_prior_csv(path, 2);
  CHECK(prior.covariance.rows() == 4);
  CHECK(prior.covariance(0, 1) == doctest::Approx(0.5));
  CHECK(prior.covariance(3, 3) == doctest::Approx(1.0));
  REQUIRE(prior.row_lines.size() == 4);
  CHECK(prior.row_lines[1] == 4);  // the blank line and the comment count as lines
  io::DeploySession session(4);
  CHECK(session.factorise(prior) >= 0.0);
  session.recover_marginals();
  CHECK(session.prior_variance()(0) == doctest::Approx(2.0));
}

TEST_CASE("CSV prior: every bad file is refused with FILE:LINE: FIELD: expected ...") {
  const std::string wrong_rows = write_temp("rows.csv", "1,0,0,0\n0,1,0,0\n0,0,1,0\n");
  CHECK(input_error([&] { io::read_prior_csv(wrong_rows, 2); }) ==
        wrong_rows + ":3: rows: expected 4 rows (grid 2 x 2), found 3");

  const std::string short_row = write_temp("short.csv", "1,0,0,0\n0,1,0\n0,0,1,0\n0,0,0,1\n");
  CHECK(input_error([&] { io::read_prior_csv(short_row, 2); }) ==
        short_row + ":2: row 1: expected 4 comma-separated numbers, found 3");

  const std::string long_row = write_temp("long.csv", "1,0,0,0,0\n0,1,0,0\n0,0,1,0\n0,0,0,1\n");
  CHECK(input_error([&] { io::read_prior_csv(long_row, 2); }).find(long_row + ":1: row 0: expected 4") == 0);

  const std::string not_number = write_temp("nan.csv", "1,0,0,0\n0,1,x,0\n0,0,1,0\n0,0,0,1\n");
  CHECK(input_error([&] { io::read_prior_csv(not_number, 2); }) ==
        not_number + ":2: row 1, column 2: expected a finite number, got 'x'");

  const std::string infinite = write_temp("inf.csv", "1,0,0,0\n0,1,0,0\n0,0,inf,0\n0,0,0,1\n");
  CHECK(input_error([&] { io::read_prior_csv(infinite, 2); }).find(":3: row 2, column 2: expected a finite") !=
        std::string::npos);

  const std::string empty_field = write_temp("empty.csv", "1,,0,0\n0,1,0,0\n0,0,1,0\n0,0,0,1\n");
  CHECK(input_error([&] { io::read_prior_csv(empty_field, 2); }).find(":1: row 0, column 1: expected a finite") !=
        std::string::npos);

  const std::string negative = write_temp("neg.csv", "1,0,0,0\n0,-1,0,0\n0,0,1,0\n0,0,0,1\n");
  CHECK(input_error([&] {
          io::read_prior_csv(negative, 2);
        }).find(":2: row 1, column 1: expected a positive variance") != std::string::npos);

  const std::string asymmetric = write_temp("asym.csv", "1,0.5,0,0\n0.4,1,0,0\n0,0,1,0\n0,0,0,1\n");
  const std::string asym_message = input_error([&] { io::read_prior_csv(asymmetric, 2); });
  CHECK(asym_message.find(asymmetric + ":1: row 0, column 1: expected a symmetric matrix") == 0);
  CHECK(asym_message.find("(line 2)") != std::string::npos);

  const std::string missing = "/nonexistent/sextant_prior.csv";
  CHECK(input_error([&] { io::read_prior_csv(missing, 2); }).find(missing + ": file: expected a readable") == 0);
}

TEST_CASE("CSV prior: symmetric but not positive definite is refused at the failing row's line") {
  // Rows 2 and 3 (lines 3 and 4) are equal: the trailing 2 x 2 block is singular,
  // so the bottom-up factorisation fails at row 2.
  const std::string path = write_temp("notpd.csv",
                                      "1,0,0,0\n"
                                      "0,1,0,0\n"
                                      "0,0,1,1\n"
                                      "0,0,1,1\n");
  const io::DeployPrior prior = io::read_prior_csv(path, 2);
  io::DeploySession session(4);
  const std::string message = input_error([&] { session.factorise(prior); });
  CHECK(message.find(path + ":3: row 2: expected a symmetric positive definite covariance") == 0);

  // An indefinite one: eigenvalues 3 and -1 in the first block.
  const std::string indefinite = write_temp("indef.csv", "1,2,0,0\n2,1,0,0\n0,0,1,0\n0,0,0,1\n");
  const io::DeployPrior bad = io::read_prior_csv(indefinite, 2);
  CHECK(input_error([&] { session.factorise(bad); }).find(indefinite + ":1: row 0: expected a symmetric positive") ==
        0);
}

TEST_CASE("generated priors are symmetric positive definite and reproducible") {
  const io::DeployPrior random = io::make_random_prior(5, 7);
  CHECK((random.covariance - random.covariance.transpose()).cwiseAbs().maxCoeff() == doctest::Approx(0.0));
  CHECK((io::make_random_prior(5, 7).covariance - random.covariance).cwiseAbs().maxCoeff() == doctest::Approx(0.0));
  CHECK((io::make_random_prior(5, 8).covariance - random.covariance).cwiseAbs().maxCoeff() > 0.01);
  const io::DeployPrior smooth = io::make_smooth_prior(6, 2.0, 0.01, 3);
  CHECK((smooth.covariance - smooth.covariance.transpose()).cwiseAbs().maxCoeff() == doctest::Approx(0.0));
  // Neighbours are strongly correlated, far cells hardly at all.
  const double c01 = smooth.covariance(0, 1) / std::sqrt(smooth.covariance(0, 0) * smooth.covariance(1, 1));
  const double cfar = smooth.covariance(0, 35) / std::sqrt(smooth.covariance(0, 0) * smooth.covariance(35, 35));
  CHECK(c01 > 0.8);
  CHECK(cfar < 0.01);
  for (const io::DeployPrior* p : {&random, &smooth}) {
    io::DeploySession session(p->covariance.rows());
    session.factorise(*p);
    session.recover_marginals();
    CHECK((session.prior_variance() - p->covariance.diagonal()).cwiseAbs().maxCoeff() < 1e-9);
  }
}

TEST_CASE("CSV prior limits: numbers, lines and files beyond their limits are refused with FILE:LINE: FIELD") {
  const std::string long_number = std::string(SEXTANT_SOURCE_DIR) + "/tests/data/prior/bad/number-too-long.csv";
  CHECK(
      input_error([&] { io::read_prior_csv(long_number, 2); }) ==
      long_number +
          ":3: row 1, column 2: expected a number of at most 64 characters, got 70 starting '0.000000000000000000...'");

  // A comment line of 1 MiB + 1 bytes: every line counts, comments too.
  const std::string long_line =
      write_temp("longline.csv", "# " + std::string(io::kMaxPriorLineBytes - 1, 'x') + "\n1\n");
  CHECK(input_error([&] { io::read_prior_csv(long_line, 1); }) ==
        long_line + ":1: line: expected at most 1048576 bytes per line, got 1048577");
  const std::string at_limit = write_temp("atlimit.csv", "# " + std::string(io::kMaxPriorLineBytes - 2, 'x') + "\n1\n");
  CHECK(io::read_prior_csv(at_limit, 1).covariance(0, 0) == 1.0);

  const std::string huge = write_temp("huge.csv", "1\n");
  std::filesystem::resize_file(huge, io::kMaxPriorFileBytes + 1);  // sparse: no disk used
  CHECK(input_error([&] { io::read_prior_csv(huge, 1); }) ==
        huge + ": file: expected at most 268435456 bytes, got 268435457");
  std::filesystem::remove(huge);
}
