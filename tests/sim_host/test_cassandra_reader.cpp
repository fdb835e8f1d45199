// The Cassandra .POMDP reader and writer on good input: every form of the
// format, wildcards and overrides, costs, start forms, the reward reduction,
// Tiger, and exact write -> read round trips.
#include <doctest/doctest.h>

#include <bit>
#include <cstdint>
#include <string>

#include "cli_common.hpp"
#include "io/pomdp_file.hpp"
#include "io/random_pomdp.hpp"

using sextant::io::parse_cassandra_pomdp;
using sextant::io::PomdpTables;

namespace {

PomdpTables parse(const std::string& text) { return parse_cassandra_pomdp(text, "test.pomdp"); }

// Bit-for-bit equality (a round trip must not move a single ulp).
bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

bool same(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!same(a[i], b[i])) return false;
  }
  return true;
}

void check_same_tables(const PomdpTables& a, const PomdpTables& b) {
  CHECK(a.num_states == b.num_states);
  CHECK(a.num_actions == b.num_actions);
  CHECK(a.num_observations == b.num_observations);
  CHECK(same(a.discount, b.discount));
  CHECK(same(a.transition, b.transition));
  CHECK(same(a.observation, b.observation));
  CHECK(same(a.reward, b.reward));
  CHECK(same(a.initial_belief, b.initial_belief));
  CHECK(a.state_names == b.state_names);
  CHECK(a.action_names == b.action_names);
  CHECK(a.observation_names == b.observation_names);
}

// A two-state, one-action, two-observation preamble for the T/O/R tests.
const std::string kSmall =
    "states: a b\n"
    "actions: go\n"
    "observations: x y\n";
const std::string kSmallObservations = "O: go uniform\n";

}  // namespace

TEST_CASE("Tiger from examples/ loads with the expected numbers") {
  const PomdpTables m = sextant::io::read_cassandra_pomdp(std::string(SEXTANT_SOURCE_DIR) + "/examples/tiger.pomdp");
  REQUIRE(m.num_states == 2);
  REQUIRE(m.num_actions == 3);
  REQUIRE(m.num_observations == 2);
  CHECK(m.discount == doctest::Approx(0.95));
  CHECK(m.state_names == std::vector<std::string>{"tiger-left", "tiger-right"});
  CHECK(m.action_names == std::vector<std::string>{"listen", "open-left", "open-right"});
  CHECK(m.observation_names == std::vector<std::string>{"tiger-left", "tiger-right"});
  const sextant::TabularPomdp v = m.view();
  CHECK(sextant::validate(v) == sextant::Status::ok);
  // listen: identity; opening: uniform reset.
  CHECK(v.T(0, 0, 0) == doctest::Approx(1.0));
  CHECK(v.T(0, 0, 1) == doctest::Approx(0.0));
  CHECK(v.T(0, 1, 1) == doctest::Approx(1.0));
  for (int a = 1; a < 3; ++a) {
    for (int s = 0; s < 2; ++s) {
      for (int sn = 0; sn < 2; ++sn) CHECK(v.T(a, s, sn) == doctest::Approx(0.5));
    }
  }
  CHECK(v.O(0, 0, 0) == doctest::Approx(0.85));
  CHECK(v.O(0, 0, 1) == doctest::Approx(0.15));
  CHECK(v.O(0, 1, 0) == doctest::Approx(0.15));
  CHECK(v.O(0, 1, 1) == doctest::Approx(0.85));
  CHECK(v.O(1, 0, 0) == doctest::Approx(0.5));
  CHECK(v.O(2, 1, 1) == doctest::Approx(0.5));
  // R(s, a): exact values, no rounding from the reduction.
  CHECK(same(v.R(0, 0), -1.0));
  CHECK(same(v.R(1, 0), -1.0));
  CHECK(same(v.R(0, 1), -100.0));
  CHECK(same(v.R(1, 1), 10.0));
  CHECK(same(v.R(0, 2), 10.0));
  CHECK(same(v.R(1, 2), -100.0));
  CHECK(v.initial_belief[0] == doctest::Approx(0.5));
  CHECK(v.initial_belief[1] == doctest::Approx(0.5));
}

TEST_CASE("every example in examples/ loads and validates") {
  for (const char* name : {"tiger.pomdp", "two-state-toy.pomdp", "paper-rule-counterexample.pomdp"}) {
    INFO(name);
    const PomdpTables m = sextant::io::read_cassandra_pomdp(std::string(SEXTANT_SOURCE_DIR) + "/examples/" + name);
    CHECK(sextant::validate(m.view()) == sextant::Status::ok);
  }
}

TEST_CASE("the counterexample of docs/algorithm.md section 3 has the specified structure") {
  const PomdpTables m =
      sextant::io::read_cassandra_pomdp(std::string(SEXTANT_SOURCE_DIR) + "/examples/paper-rule-counterexample.pomdp");
  REQUIRE(m.num_states == 8);
  REQUIRE(m.num_actions == 2);
  CHECK(m.state_names == std::vector<std::string>{"L0", "R0", "L1", "R1", "L2", "R2", "goal", "pit"});
  const sextant::TabularPomdp v = m.view();
  CHECK(same(v.discount, 1.0));
  CHECK(same(v.initial_belief[0], 0.5));
  CHECK(same(v.initial_belief[1], 0.5));
  for (int a = 0; a < 2; ++a) {
    CHECK(same(v.T(a, 0, 2), 1.0));  // L0 -> L1
    CHECK(same(v.T(a, 2, 4), 1.0));  // L1 -> L2
    CHECK(same(v.T(a, 1, 3), 1.0));  // R0 -> R1
    CHECK(same(v.T(a, 3, 5), 1.0));  // R1 -> R2
    CHECK(same(v.T(a, 6, 6), 1.0));  // goal absorbing
    CHECK(same(v.T(a, 7, 7), 1.0));  // pit absorbing
    CHECK(same(v.R(6, a), 10.0));
    CHECK(same(v.R(7, a), -10.0));
    for (int s = 0; s < 6; ++s) CHECK(same(v.R(s, a), 0.0));
  }
  CHECK(same(v.T(0, 4, 6), 1.0));  // L2, action 0 -> goal
  CHECK(same(v.T(1, 4, 7), 1.0));  // L2, action 1 -> pit
  CHECK(same(v.T(0, 5, 7), 1.0));  // R2 the reverse
  CHECK(same(v.T(1, 5, 6), 1.0));
  // Uninformative observations: O(z|s') does not depend on s'.
  for (int a = 0; a < 2; ++a) {
    for (int s = 0; s < 8; ++s) {
      for (int z = 0; z < m.num_observations; ++z) CHECK(same(v.O(a, s, z), v.O(0, 0, z)));
    }
  }
}

TEST_CASE("declarations by count use indices; labels fall back to indices") {
  const PomdpTables m = parse(
      "states: 3\nactions: 2\nobservations: 1\n"
      "T: * identity\nO: * uniform\n"
      "R: 1 : 2 : * : * 4.5\n");
  CHECK(m.num_states == 3);
  CHECK(m.state_names.empty());
  CHECK(m.action_names.empty());
  CHECK(m.state_label(2) == "2");
  CHECK(same(m.view().R(2, 1), 4.5));
  CHECK(same(m.view().R(1, 1), 0.0));  // rewards default to 0
  CHECK(same(m.discount, 1.0));        // discount defaults to 1 (docs/algorithm.md section 1)
  for (double p : m.initial_belief) CHECK(p == doctest::Approx(1.0 / 3.0));  // start defaults to uniform
}

TEST_CASE("T: single entries, rows, matrices, identity, uniform, reset") {
  SUBCASE("single entries, names and indices mixed") {
    const PomdpTables m =
        parse(kSmall + "T: go : a : a 0.25\nT: 0 : 0 : b 0.75\nT: go : 1 : b 1\n" + kSmallObservations);
    const sextant::TabularPomdp v = m.view();
    CHECK(same(v.T(0, 0, 0), 0.25));
    CHECK(same(v.T(0, 0, 1), 0.75));
    CHECK(same(v.T(0, 1, 0), 0.0));
    CHECK(same(v.T(0, 1, 1), 1.0));
  }
  SUBCASE("a row") {
    const PomdpTables m = parse(kSmall + "T: go : a\n0.5 0.5\nT: go : b\n0 1\n" + kSmallObservations);
    CHECK(same(m.view().T(0, 0, 1), 0.5));
    CHECK(same(m.view().T(0, 1, 1), 1.0));
  }
  SUBCASE("a matrix, split over lines any way") {
    const PomdpTables m = parse(kSmall + "T: go\n0.1 0.9 0.2\n 0.8\n" + kSmallObservations);
    CHECK(same(m.view().T(0, 0, 0), 0.1));
    CHECK(same(m.view().T(0, 0, 1), 0.9));
    CHECK(same(m.view().T(0, 1, 0), 0.2));
    CHECK(same(m.view().T(0, 1, 1), 0.8));
  }
  SUBCASE("identity and uniform") {
    const PomdpTables id = parse(kSmall + "T: go identity\n" + kSmallObservations);
    CHECK(same(id.view().T(0, 0, 0), 1.0));
    CHECK(same(id.view().T(0, 0, 1), 0.0));
    const PomdpTables un = parse(kSmall + "T: go uniform\n" + kSmallObservations);
    CHECK(same(un.view().T(0, 1, 0), 0.5));
    const PomdpTables row = parse(kSmall + "T: go identity\nT: go : b uniform\n" + kSmallObservations);
    CHECK(same(row.view().T(0, 0, 0), 1.0));
    CHECK(same(row.view().T(0, 1, 0), 0.5));
  }
  SUBCASE("reset: the row is the start distribution") {
    const PomdpTables m = parse(kSmall + "start: 0.25 0.75\nT: go : * reset\n" + kSmallObservations);
    CHECK(same(m.view().T(0, 0, 1), 0.75));
    CHECK(same(m.view().T(0, 1, 0), 0.25));
  }
  SUBCASE("wildcards in every position, later entries override earlier ones") {
    const PomdpTables m = parse(
        "states: a b c\nactions: u v\nobservations: x\n"
        "T: * : * : * 0.5\n"  // everything 0.5 (rows sum to 1.5 until overridden)
        "T: * : * : a 0\n"    // column a cleared: rows now 0.5 + 0.5
        "T: v : c\n1 0 0\n"   // one row replaced
        "T: u : * : b 0.25\nT: u : * : c 0.75\n"
        "O: * : * : * 1\n");
    const sextant::TabularPomdp v = m.view();
    for (int s = 0; s < 3; ++s) {
      CHECK(same(v.T(0, s, 0), 0.0));
      CHECK(same(v.T(0, s, 1), 0.25));
      CHECK(same(v.T(0, s, 2), 0.75));
    }
    CHECK(same(v.T(1, 0, 1), 0.5));
    CHECK(same(v.T(1, 0, 2), 0.5));
    CHECK(same(v.T(1, 2, 0), 1.0));
    CHECK(same(v.T(1, 2, 1), 0.0));
  }
}

TEST_CASE("O: single entries, rows, matrices, identity, uniform") {
  const std::string t = "T: go identity\n";
  SUBCASE("single entries and wildcards") {
    const PomdpTables m =
        parse(kSmall + t + "O: * : * : x 0.5\nO: go : * : y 0.5\nO: go : b : x 0.1\nO: 0 : 1 : 1 0.9\n");
    CHECK(same(m.view().O(0, 0, 0), 0.5));
    CHECK(same(m.view().O(0, 1, 0), 0.1));
    CHECK(same(m.view().O(0, 1, 1), 0.9));
  }
  SUBCASE("rows and a matrix (rows: states reached)") {
    const PomdpTables r = parse(kSmall + t + "O: go : a\n0.3 0.7\nO: go : b uniform\n");
    CHECK(same(r.view().O(0, 0, 1), 0.7));
    CHECK(same(r.view().O(0, 1, 1), 0.5));
    const PomdpTables mx = parse(kSmall + t + "O: go\n0.3 0.7\n0.6 0.4\n");
    CHECK(same(mx.view().O(0, 1, 0), 0.6));
  }
  SUBCASE("identity when |Z| = |X|, uniform otherwise") {
    const PomdpTables id = parse(kSmall + t + "O: go identity\n");
    CHECK(same(id.view().O(0, 0, 0), 1.0));
    CHECK(same(id.view().O(0, 1, 0), 0.0));
    const PomdpTables un = parse("states: 2\nactions: 1\nobservations: 4\nT: 0 identity\nO: 0 uniform\n");
    CHECK(same(un.view().O(0, 1, 3), 0.25));
  }
}

TEST_CASE("start: vector, uniform, a state, an index, include, exclude") {
  const std::string body = "T: * identity\nO: * uniform\n";
  const std::string pre = "states: a b c d\nactions: go\nobservations: x\n";
  const auto start = [&](const std::string& line) { return parse(pre + line + "\n" + body).initial_belief; };
  CHECK(same(start("start: 0.1 0.2 0.3 0.4"), {0.1, 0.2, 0.3, 0.4}));
  CHECK(same(start("start: uniform"), {0.25, 0.25, 0.25, 0.25}));
  CHECK(same(start("start: c"), {0.0, 0.0, 1.0, 0.0}));
  CHECK(same(start("start: 1"), {0.0, 1.0, 0.0, 0.0}));
  CHECK(same(start("start include: a d"), {0.5, 0.0, 0.0, 0.5}));
  CHECK(same(start("start exclude: 0"), {0.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0}));
  // '*' in a list stands for every state, however often it is repeated.
  CHECK(same(start("start include: b * * c *"), {0.25, 0.25, 0.25, 0.25}));
  CHECK_THROWS_WITH_AS(parse(pre + "start exclude: * a *\n" + body),
                       doctest::Contains("expected at least one state left"), sextant::cli::InputError);
  CHECK(same(start("# no start line"), {0.25, 0.25, 0.25, 0.25}));
  // start may come after the T: and O: entries too.
  CHECK(same(parse(pre + body + "start: b\n").initial_belief, {0.0, 1.0, 0.0, 0.0}));
}

TEST_CASE("numbers in any usual float syntax; comments, CRLF, free layout") {
  const PomdpTables m = parse(
      "# a comment line\r\n"
      "discount: .9   # trailing comment\r\n"
      "values: reward\r\n"
      "states: a b actions: go observations: x\r\n"  // several statements on one line
      "T: go\r\n"
      "+0.5 5E-1 1. 0e0\r\n"
      "O:go:*:x 1\r\n"  // no spaces around ':'
      "R: go : a : * : * -2.5e+1\n"
      "R: go : b : * : * 3\n");
  CHECK(same(m.discount, 0.9));
  CHECK(same(m.view().T(0, 0, 0), 0.5));
  CHECK(same(m.view().T(0, 0, 1), 0.5));
  CHECK(same(m.view().T(0, 1, 0), 1.0));
  CHECK(same(m.view().R(0, 0), -25.0));
  CHECK(same(m.view().R(1, 0), 3.0));
}

TEST_CASE("R: wildcards and overrides, in file order") {
  const PomdpTables m = parse(
      "states: a b\nactions: u v\nobservations: x\nT: * identity\nO: * uniform\n"
      "R: * : * : * : * -1\n"
      "R: v : * : * : * 2\n"
      "R: v : b : * : * 7\n"
      "R: * : a : * : * 0.5\n");
  const sextant::TabularPomdp v = m.view();
  CHECK(same(v.R(0, 0), 0.5));
  CHECK(same(v.R(1, 0), -1.0));
  CHECK(same(v.R(0, 1), 0.5));
  CHECK(same(v.R(1, 1), 7.0));
}

TEST_CASE("values: cost negates every reward") {
  const PomdpTables m = parse(
      "values: cost\nstates: a b\nactions: u\nobservations: x\nT: * identity\nO: * uniform\n"
      "R: u : a : * : * 3\nR: u : b : * : * -2\n");
  CHECK(same(m.view().R(0, 0), -3.0));
  CHECK(same(m.view().R(1, 0), 2.0));
}

TEST_CASE("R(s,a) = sum_{s',o} T(s'|s,a) O(o|s',a) R(a,s,s',o), checked by hand") {
  // T(.|a) = (0.25, 0.75), T(.|b) = (1, 0); O(.|s'=a) = (0.5, 0.5), O(.|s'=b) = (0.2, 0.8).
  const std::string model = kSmall +
                            "T: go : a\n0.25 0.75\nT: go : b\n1 0\n"
                            "O: go : a\n0.5 0.5\nO: go : b\n0.2 0.8\n";
  SUBCASE("depending on s' only") {
    // R = 1 except 3 on reaching b: R(a) = 0.25 * 1 + 0.75 * 3 = 2.5; R(b) = 1.
    const PomdpTables m = parse(model + "R: * : * : * : * 1\nR: go : * : b : * 3\n");
    CHECK(m.view().R(0, 0) == doctest::Approx(2.5));
    CHECK(m.view().R(1, 0) == doctest::Approx(1.0));
  }
  SUBCASE("depending on s' and o") {
    // Reaching b and seeing y pays 10: R(a) = 0.25 * 1 + 0.75 * (0.2 * 3 + 0.8 * 10) = 6.7.
    const PomdpTables m = parse(model + "R: * : * : * : * 1\nR: go : * : b : * 3\nR: go : * : b : y 10\n");
    CHECK(m.view().R(0, 0) == doctest::Approx(6.7));
    CHECK(m.view().R(1, 0) == doctest::Approx(1.0));
  }
  SUBCASE("the row form over observations and the matrix form") {
    // R: go : a : b  row (3, 10) gives the same as above; the matrix form for s = b: only (a, x) counts.
    const PomdpTables m = parse(model + "R: go : a : a : * 1\nR: go : a : b\n3 10\nR: go : b\n4 8\n100 100\n");
    CHECK(m.view().R(0, 0) == doctest::Approx(6.7));
    CHECK(m.view().R(1, 0) == doctest::Approx(1.0 * (0.5 * 4 + 0.5 * 8)));
  }
  SUBCASE("a later (a, s) entry drops the finer form") {
    const PomdpTables m = parse(model + "R: go : * : b : y 10\nR: go : a : * : * 5\n");
    CHECK(same(m.view().R(0, 0), 5.0));
    CHECK(m.view().R(1, 0) == doctest::Approx(0.0));
  }
  SUBCASE("cost negates the reduced value") {
    const PomdpTables m = parse("values: cost\n" + model + "R: * : * : * : * 1\nR: go : * : b : y 10\n");
    CHECK(m.view().R(0, 0) == doctest::Approx(-(0.25 + 0.75 * (0.2 + 0.8 * 10))));
  }
}

TEST_CASE("write -> read is exact") {
  SUBCASE("Tiger, with names") {
    const PomdpTables m = sextant::io::read_cassandra_pomdp(std::string(SEXTANT_SOURCE_DIR) + "/examples/tiger.pomdp");
    check_same_tables(parse(sextant::io::write_cassandra_pomdp(m)), m);
  }
  SUBCASE("random problems, declared by count") {
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      const PomdpTables m =
          sextant::io::make_random_pomdp(1 + static_cast<int>(seed % 5), 1 + static_cast<int>(seed % 3),
                                         1 + static_cast<int>(seed % 4), seed, 0.9, -1e6, 1e-7);
      check_same_tables(parse(sextant::io::write_cassandra_pomdp(m, "header\nsecond line")), m);
    }
  }
  SUBCASE("awkward numbers: tiny, huge, negative zero, one ulp off 1") {
    PomdpTables m = parse("states: 2\nactions: 1\nobservations: 1\nT: 0 identity\nO: 0 uniform\n");
    m.reward = {5e-324, -1.7976931348623157e308};
    m.transition = {0.1, 0.9, 0.30000000000000004, 0.7};
    m.discount = 0.99999999999999989;
    m.initial_belief = {1.0 / 3.0, 2.0 / 3.0};
    check_same_tables(parse(sextant::io::write_cassandra_pomdp(m)), m);
  }
}

TEST_CASE("a missing file is an InputError naming the file") {
  const std::string path = std::string(SEXTANT_SOURCE_DIR) + "/tests/data/pomdp/no-such-file.pomdp";
  try {
    (void)sextant::io::read_cassandra_pomdp(path);
    FAIL("expected an InputError");
  } catch (const sextant::cli::InputError& e) {
    CHECK(std::string(e.what()).rfind(path + ": file: expected a readable file", 0) == 0);
  }
}
