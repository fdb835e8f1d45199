// `sextant deploy` end to end through its command function: exit codes of the
// contract (2 bad flags, 3 bad files), the files it writes, nothing
// half-written on failure.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sextant::cli {
int cmd_deploy(int argc, char** argv);
}

namespace {

int deploy(std::vector<std::string> args) {
  args.insert(args.begin(), "deploy");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return sextant::cli::cmd_deploy(static_cast<int>(argv.size()), argv.data());
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("sextant_test_deploy_cli_" + name)).string();
}

}  // namespace

TEST_CASE("deploy: usage errors exit 2") {
  CHECK(deploy({"--grid", "4", "--sensors", "2"}) == 2);                       // --method missing
  CHECK(deploy({"--grid", "0", "--sensors", "1", "--method", "exact"}) == 2);  // grid range
  CHECK(deploy({"--grid", "51", "--sensors", "1", "--method", "exact"}) == 2);
  CHECK(deploy({"--grid", "3", "--sensors", "10", "--method", "exact"}) == 2);  // k > n
  CHECK(deploy({"--grid", "3", "--sensors", "2", "--method", "greedy"}) == 2);  // method name
  CHECK(deploy({"--grid", "3", "--sensors", "2", "--method", "exact", "--noise-var", "0"}) == 2);
  CHECK(deploy({"--grid", "3", "--sensors", "2", "--method", "exact", "--noise-var", "-1"}) == 2);
  CHECK(deploy({"--grid", "3", "--sensors", "2", "--method", "exact", "--prior", "smooth", "--length-scale", "0"}) ==
        2);
  CHECK(deploy({"--grid", "3", "--sensors", "2", "--method", "exact", "--origin", "1;2", "--beacons-out", "x"}) == 2);
  CHECK(deploy({"--grid", "3", "--sensors", "2", "--method", "exact", "--scenario", "base.json"}) == 2);
  CHECK(deploy({"--grid", "3", "--sensors", "2", "--method", "exact", "--prior", "smooth", "--prior-cov", "x.csv"}) ==
        2);
  CHECK(deploy({"--grid", "3", "--sensors", "2", "--method", "exact", "--bogus"}) == 2);
}

TEST_CASE("deploy: bad input files exit 3 and write nothing") {
  const std::string csv = temp_path("asym.csv");
  std::ofstream(csv) << "1,0.5,0,0\n0.4,1,0,0\n0,0,1,0\n0,0,0,1\n";
  const std::string out = temp_path("never.json");
  std::filesystem::remove(out);
  CHECK(deploy({"--grid", "2", "--sensors", "1", "--method", "exact", "--prior-cov", csv, "--beacons-out", out}) == 3);
  CHECK_FALSE(std::filesystem::exists(out));
  CHECK(deploy({"--grid", "2", "--sensors", "1", "--method", "exact", "--prior-cov", "/nonexistent.csv"}) == 3);
  const std::string not_pd = temp_path("notpd.csv");
  std::ofstream(not_pd) << "1,0,0,0\n0,1,0,0\n0,0,1,1\n0,0,1,1\n";
  CHECK(deploy({"--grid", "2", "--sensors", "1", "--method", "naive", "--prior-cov", not_pd}) == 3);
  const std::string base = temp_path("bad_base.json");
  std::ofstream(base) << "{ \"goal\": }";
  CHECK(deploy({"--grid", "2", "--sensors", "1", "--method", "exact", "--beacons-out", out, "--scenario", base}) == 3);
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("deploy: writes the heat map and the beacon scenario over a base scenario") {
  const std::string base = temp_path("base.json");
  std::ofstream(base) << R"({"goal": [5, 5], "beacons": [[0, 0]], "steps": 40})";
  const std::string scenario = temp_path("scenario.json");
  const std::string svg = temp_path("heat.svg");
  CHECK(deploy({"--grid",   "6",      "--sensors",     "3",      "--method",   "conservative", "--prior",     "smooth",
                "--seed",   "2",      "--beacons-out", scenario, "--scenario", base,           "--cell-size", "2",
                "--origin", "-3,1.5", "--svg",         svg,      "--json"}) == 0);
  std::ifstream in(scenario);
  const nlohmann::json written = nlohmann::json::parse(in);
  CHECK(written["goal"] == nlohmann::json::array({5, 5}));
  CHECK(written["steps"] == 40);
  REQUIRE(written["beacons"].size() == 3);
  for (const auto& b : written["beacons"]) {
    // Cell centres: x = -3 + (col + 0.5) * 2 in [-2, 8], y = 1.5 + (row + 0.5) * 2 in [2.5, 12.5].
    const double x = b[0].get<double>(), y = b[1].get<double>();
    CHECK(x >= -2.0);
    CHECK(x <= 8.0);
    CHECK(y >= 2.5);
    CHECK(y <= 12.5);
    CHECK(std::fmod(x + 2.0, 2.0) == doctest::Approx(0.0));
  }
  CHECK(std::filesystem::file_size(svg) > 1000);
  CHECK(deploy({"--grid", "4", "--sensors", "16", "--method", "naive"}) == 0);  // every cell once
}
