#pragma once
// Discrete POMDPs on the host: owning storage for the tables, and the
// Cassandra .POMDP format (docs/pomdp-format.md says what we accept).
//
// The host reads a file once, before planning, into PomdpTables (heap is fine
// here); the planner only ever sees the non-owning core view TabularPomdp.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sextant/pomdp/tabular_pomdp.hpp"

namespace sextant::io {

// Limits on what a file may hold, so that a hostile or mistyped file fails
// with a message instead of exhausting memory or time (docs/pomdp-format.md,
// "Limits").
// The file itself (or standard input): 2^30 bytes = 1 GiB.
inline constexpr std::size_t kMaxFileBytes = std::size_t{1} << 30;
// One word or number: names and numbers far longer than any real file's.
inline constexpr std::size_t kMaxTokenBytes = 256;
inline constexpr int kMaxStates = 100000;
inline constexpr int kMaxActions = 100000;
inline constexpr int kMaxObservations = 100000;
// A*S*S + A*S*Z + S*A doubles (plus any s'/o-dependent rewards while reading):
// 2^27 entries = 1 GiB.
inline constexpr std::uint64_t kMaxTableEntries = std::uint64_t{1} << 27;
// The table cells the statements of a file may write in all (wildcards
// repeated can each cover a whole table): kCellBudgetFactor times the table
// entries, plus kCellBudgetExtra. A file that writes each cell once uses one
// times the tables; one that sets a default and overrides it, about two.
inline constexpr std::uint64_t kCellBudgetFactor = 8;
inline constexpr std::uint64_t kCellBudgetExtra = std::uint64_t{1} << 24;

struct PomdpTables {
  int num_states = 0;
  int num_actions = 0;
  int num_observations = 0;
  double discount = 1.0;
  std::vector<double> transition;      // T(s'|s,a) at [(a * S + s) * S + s']
  std::vector<double> observation;     // O(z|s',a) at [(a * S + s') * Z + z]
  std::vector<double> reward;          // R(s,a) at [s * A + a], already reduced
  std::vector<double> initial_belief;  // b0(s) at [s]
  // Names in file order; empty when the file declared a count instead.
  std::vector<std::string> state_names;
  std::vector<std::string> action_names;
  std::vector<std::string> observation_names;

  // Valid while this object lives and its vectors are not resized.
  TabularPomdp view() const;

  // The name, or the index as text when the file gave a count.
  std::string state_label(int s) const;
  std::string action_label(int a) const;
  std::string observation_label(int z) const;
};

// Reads a Cassandra .POMDP file ("-" reads standard input). Throws
// sextant::cli::InputError "FILE:LINE: FIELD: expected ..., got ..." on any
// problem (the tables then satisfy validate(view(), 1e-6)).
PomdpTables read_cassandra_pomdp(const std::string& path);

// The same on text already in memory; `name_for_messages` stands for FILE.
PomdpTables parse_cassandra_pomdp(std::string_view text, const std::string& name_for_messages);

// Writes explicit numbers (shortest round-trip form: reading the text back
// gives bit-identical tables). `header_comment` lines are written as '# ...'.
std::string write_cassandra_pomdp(const PomdpTables& tables, std::string_view header_comment = {});

}  // namespace sextant::io
