// `sextant random-pomdp` end to end: its stdout parses back with the reader
// into exactly the tables make_random_pomdp builds for the same arguments.
#include <doctest/doctest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <string>

#include "io/pomdp_file.hpp"
#include "io/random_pomdp.hpp"

namespace {

// Runs a shell command; returns its stdout and sets `status` to its exit code.
std::string run(const std::string& command, int& status) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int raw = pclose(pipe);
  status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("random-pomdp output reads back as make_random_pomdp's tables, bit for bit") {
  struct Case {
    int S, A, Z;
    std::uint64_t seed;
    const char* extra;
    double discount, rmin, rmax;
  };
  const Case cases[] = {
      {2, 2, 2, 1, "", 0.95, 0.0, 1.0},
      {5, 3, 4, 7, "--discount 1 --reward-min -5 --reward-max 5", 1.0, -5.0, 5.0},
      {1, 1, 1, 0, "", 0.95, 0.0, 1.0},
      {30, 4, 10, 18446744073709551615ull, "--discount 0.5 --reward-min 0.25 --reward-max 0.25", 0.5, 0.25, 0.25},
  };
  for (const Case& c : cases) {
    const std::string command = std::string(SEXTANT_BINARY) + " random-pomdp --states " + std::to_string(c.S) +
                                " --actions " + std::to_string(c.A) + " --observations " + std::to_string(c.Z) +
                                " --seed " + std::to_string(c.seed) + " " + c.extra;
    INFO(command);
    int status = -1;
    const std::string text = run(command, status);
    REQUIRE(status == 0);
    const sextant::io::PomdpTables got = sextant::io::parse_cassandra_pomdp(text, "random-pomdp stdout");
    const sextant::io::PomdpTables want =
        sextant::io::make_random_pomdp(c.S, c.A, c.Z, c.seed, c.discount, c.rmin, c.rmax);
    CHECK(sextant::validate(got.view()) == sextant::Status::ok);
    CHECK(got.num_states == c.S);
    CHECK(got.num_actions == c.A);
    CHECK(got.num_observations == c.Z);
    CHECK(std::bit_cast<std::uint64_t>(got.discount) == std::bit_cast<std::uint64_t>(want.discount));
    CHECK(same_bits(got.transition, want.transition));
    CHECK(same_bits(got.observation, want.observation));
    CHECK(same_bits(got.reward, want.reward));
    CHECK(same_bits(got.initial_belief, want.initial_belief));
  }
}
