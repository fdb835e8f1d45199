// The deployment session (all three methods from one prior), the beacon
// scenario it writes, and the SVG heat map.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_common.hpp"
#include "io/deploy_beacons.hpp"
#include "io/deploy_prior.hpp"
#include "io/deploy_session.hpp"
#include "report/deploy_heatmap.hpp"

namespace io = sextant::io;
using sextant::infospace::Index;
using sextant::infospace::Method;

namespace {
std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("sextant_test_deploy_" + name)).string();
}
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream b;
  b << in.rdbuf();
  return b.str();
}
std::vector<Index> cells(const io::DeployRun& run) {
  std::vector<Index> out;
  for (const auto& d : run.decisions) out.push_back(d.cell);
  return out;
}
std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("session: the three methods take the same decisions from one prior, each from a fresh copy") {
  for (const bool smooth : {false, true}) {
    const io::DeployPrior prior = smooth ? io::make_smooth_prior(8, 2.5, 0.01, 4) : io::make_random_prior(8, 4);
    io::DeploySession session(64);
    session.factorise(prior);
    session.recover_marginals();
    const io::DeployRun naive = session.run(Method::naive, 0.1, 8, true);
    const io::DeployRun conservative = session.run(Method::conservative, 0.1, 8, true);
    const io::DeployRun exact = session.run(Method::exact, 0.1, 8, true);
    CHECK(cells(naive) == cells(exact));
    CHECK(cells(conservative) == cells(exact));
    CHECK(naive.log_det_posterior == doctest::Approx(exact.log_det_posterior).epsilon(1e-10));
    CHECK(naive.log_det_posterior > naive.log_det_prior);
    // The naive run's posterior variances come from the recursion, the others
    // from the downdate: the same numbers.
    CHECK((naive.posterior_variance - exact.posterior_variance).cwiseAbs().maxCoeff() < 1e-10);
    CHECK((exact.posterior_variance.array() <= session.prior_variance().array() + 1e-15).all());
  }
}

TEST_CASE("session: non-uniform weights can make the conservative decisions differ") {
  const io::DeployPrior prior = io::make_random_prior(8, 4);
  io::DeploySession session(64);
  session.factorise(prior);
  session.recover_marginals();
  const io::DeployRun exact = session.run(Method::exact, 0.1, 5, false);
  // Weights proportional to the squared prior variances reverse the
  // conservative preference (see test_infospace_lemmas).
  Eigen::VectorXd w = session.prior_variance().cwiseAbs2();
  session.set_weights(w / w.sum());
  const io::DeployRun conservative = session.run(Method::conservative, 0.1, 5, false);
  CHECK(cells(conservative) != cells(exact));
  CHECK_THROWS(session.set_weights(Eigen::VectorXd::Constant(64, 1.0)));
}

TEST_CASE("beacons: cell centres from grid placement; the base scenario's other keys are kept") {
  io::GridPlacement placement;
  placement.grid = 4;
  placement.cell_size = 2.0;
  placement.origin_x = -1.0;
  placement.origin_y = 10.0;
  // cell 6 = row 1, col 2 -> (-1 + 2.5 * 2, 10 + 1.5 * 2) = (4, 13); cell 0 -> (0, 11).
  const nlohmann::json beacons = io::beacon_positions({6, 0}, placement);
  CHECK(beacons.dump() == "[[4.0,13.0],[0.0,11.0]]");

  const nlohmann::json base = {{"goal", {9.0, 9.0}}, {"beacons", {{1.0, 1.0}}}, {"noise", "literal"}};
  const nlohmann::json scenario = io::scenario_with_beacons(base, beacons);
  CHECK(scenario["goal"] == base["goal"]);
  CHECK(scenario["noise"] == "literal");
  CHECK(scenario["beacons"] == beacons);
  CHECK(io::scenario_with_beacons(nlohmann::json::object(), beacons).size() == 1);

  const std::string out = temp_path("scenario.json");
  io::write_file_atomically(out, scenario.dump(2));
  CHECK(nlohmann::json::parse(slurp(out)) == scenario);
  CHECK_FALSE(std::filesystem::exists(out + ".tmp"));
  CHECK(io::read_json_object(out) == scenario);
}

TEST_CASE("beacons: a bad base scenario is an input error naming file and line") {
  const std::string broken = temp_path("broken.json");
  std::ofstream(broken) << "{\n  \"goal\": [1, 2],\n  \"beacons\": [1,, 2]\n}\n";
  try {
    io::read_json_object(broken);
    FAIL("expected an InputError");
  } catch (const sextant::cli::InputError& e) {
    CHECK(std::string(e.what()).find(broken + ":3: json: expected valid JSON") == 0);
  }
  const std::string array = temp_path("array.json");
  std::ofstream(array) << "[1, 2]\n";
  CHECK_THROWS_WITH_AS(io::read_json_object(array),
                       (array + ":1: top level: expected a JSON object (the scenario's keys), got array").c_str(),
                       sextant::cli::InputError);
  CHECK_THROWS_AS(io::read_json_object("/nonexistent/x.json"), sextant::cli::InputError);
}

TEST_CASE("heat map: two panels of n cells, chosen cells circled, one colour scale") {
  sextant::report::DeployHeatmapInput input;
  input.grid = 5;
  input.prior_variance = Eigen::VectorXd::LinSpaced(25, 1.0, 2.0);
  input.posterior_variance = input.prior_variance * 0.5;
  input.chosen = {24, 3};
  input.title = "test <&>";
  const std::string svg = sextant::report::deploy_heatmap_svg(input);
  CHECK(svg.rfind("<svg ", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(count(svg, "<title>cell ") == 50);
  CHECK(count(svg, "<circle ") == 8);  // two rings per chosen cell per panel
  CHECK(svg.find("test &lt;&amp;&gt;") != std::string::npos);
  CHECK(svg.find(">0.5<") != std::string::npos);  // the scale runs from the posterior's minimum
  CHECK(svg.find(">2<") != std::string::npos);    // to the prior's maximum
}
