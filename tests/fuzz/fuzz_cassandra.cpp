// libFuzzer target for the Cassandra .POMDP reader (sim_host/io/cassandra_*).
// Any input must either be refused with cli::InputError (the reader's
// documented error, exit code 3 in the CLI) or give tables that
//  - pass validate() (rows of T, O and b0 sum to 1, sizes agree), and
//  - write and read back bit-identically (write_cassandra_pomdp's promise;
//    checked for tables of up to 2^16 entries).
// Any other exception escapes and is reported by libFuzzer; crashes, hangs,
// leaks and sanitizer reports are bugs too. Replayed over
// tests/fuzz/corpus/cassandra by the host test host_fuzz_replay_cassandra.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "io/input_error.hpp"
#include "io/pomdp_file.hpp"

namespace {

void require(bool condition) {
  if (!condition) std::abort();
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sextant::io::PomdpTables tables;
  try {
    tables = sextant::io::parse_cassandra_pomdp(text, "fuzz.pomdp");
  } catch (const sextant::cli::InputError&) {
    return 0;
  }
  require(sextant::validate(tables.view(), 1e-6) == sextant::Status::ok);
  // The round trip writes every number as text: skipped for tables too large
  // to write and read again within the fuzzer's time limit.
  if (tables.transition.size() + tables.observation.size() > (std::size_t{1} << 16)) return 0;
  const std::string written = sextant::io::write_cassandra_pomdp(tables);
  const sextant::io::PomdpTables again = sextant::io::parse_cassandra_pomdp(written, "fuzz.pomdp (written)");
  require(again.num_states == tables.num_states && again.num_actions == tables.num_actions &&
          again.num_observations == tables.num_observations);
  require(std::memcmp(&again.discount, &tables.discount, sizeof(double)) == 0);
  require(same_bits(again.transition, tables.transition));
  require(same_bits(again.observation, tables.observation));
  require(same_bits(again.initial_belief, tables.initial_belief));
  require(same_bits(again.reward, tables.reward));
  require(again.state_names == tables.state_names && again.action_names == tables.action_names &&
          again.observation_names == tables.observation_names);
  return 0;
}
