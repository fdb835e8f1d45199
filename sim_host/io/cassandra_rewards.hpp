#pragma once
// Rewards of a Cassandra file while it is being read. The file gives
// R(a, s, s', o) with wildcards, later entries overriding earlier ones; the
// planner needs R(s, a) = sum_{s',o} T(s'|s,a) O(o|s',a) R(a,s,s',o)
// (docs/algorithm.md section 1).
//
// Storing R(a,s,s',o) densely would cost A*S*S*Z entries (10^10 for the
// paper's Experiment 2), yet almost every file gives rewards that depend on
// (a, s) only, or on s' but not on o. So each (a, s) pair holds the finest
// form any entry has needed: one value, a value per s', or a value per (s', o).
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace sextant::io {

class CassandraRewards {
 public:
  // `max_entries` caps the per-s' and per-(s', o) values kept in all.
  CassandraRewards(int num_states, int num_actions, int num_observations, std::uint64_t max_entries);

  // Each returns false (and changes nothing) when storing the entry would
  // exceed max_entries. s_next < 0 or z < 0 means "every" (a wildcard).
  bool set(int a, int s, int s_next, int z, double value);

  // R(s, a) at [s * A + a]; `negate` for 'values: cost'. T and O are the
  // tables in TabularPomdp layout.
  std::vector<double> reduce(const std::vector<double>& transition, const std::vector<double>& observation,
                             bool negate) const;

 private:
  std::size_t pair(int a, int s) const { return static_cast<std::size_t>(a) * states_ + s; }

  int states_, actions_, observations_;
  std::uint64_t max_entries_;
  std::uint64_t stored_entries_ = 0;
  std::vector<double> value_;                                         // per pair: R when it depends on (a, s) only
  std::unordered_map<std::size_t, std::vector<double>> by_next_;      // pair -> R per s'
  std::unordered_map<std::size_t, std::vector<double>> by_next_obs_;  // pair -> R per (s', o), [s' * Z + o]
};

}  // namespace sextant::io
