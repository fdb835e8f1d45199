#include "io/cassandra_rewards.hpp"

namespace sextant::io {

CassandraRewards::CassandraRewards(int num_states, int num_actions, int num_observations, std::uint64_t max_entries)
    : states_(num_states),
      actions_(num_actions),
      observations_(num_observations),
      max_entries_(max_entries),
      value_(static_cast<std::size_t>(num_states) * static_cast<std::size_t>(num_actions), 0.0) {}

bool CassandraRewards::set(int a, int s, int s_next, int z, double value) {
  const std::size_t p = pair(a, s);
  const auto S = static_cast<std::size_t>(states_);
  const auto Z = static_cast<std::size_t>(observations_);

  if (s_next < 0 && z < 0) {
    // R(a, s, *, *): the pair no longer depends on (s', o); finer forms die.
    value_[p] = value;
    if (auto it = by_next_.find(p); it != by_next_.end()) {
      stored_entries_ -= S;
      by_next_.erase(it);
    }
    if (auto it = by_next_obs_.find(p); it != by_next_obs_.end()) {
      stored_entries_ -= S * Z;
      by_next_obs_.erase(it);
    }
    return true;
  }

  const std::size_t first = s_next < 0 ? 0 : static_cast<std::size_t>(s_next);
  const std::size_t last = s_next < 0 ? S : first + 1;

  if (auto full = by_next_obs_.find(p); full != by_next_obs_.end() || z >= 0) {
    if (full == by_next_obs_.end()) {
      // Promote to per-(s', o) values, initialised from the current form.
      if (stored_entries_ + S * Z > max_entries_) return false;
      std::vector<double> cells(S * Z, value_[p]);
      if (auto next = by_next_.find(p); next != by_next_.end()) {
        for (std::size_t sn = 0; sn < S; ++sn) {
          for (std::size_t o = 0; o < Z; ++o) cells[sn * Z + o] = next->second[sn];
        }
        stored_entries_ -= S;
        by_next_.erase(next);
      }
      stored_entries_ += S * Z;
      full = by_next_obs_.emplace(p, std::move(cells)).first;
    }
    for (std::size_t sn = first; sn < last; ++sn) {
      if (z < 0) {
        for (std::size_t o = 0; o < Z; ++o) full->second[sn * Z + o] = value;
      } else {
        full->second[sn * Z + static_cast<std::size_t>(z)] = value;
      }
    }
    return true;
  }

  auto next = by_next_.find(p);
  if (next == by_next_.end()) {
    if (stored_entries_ + S > max_entries_) return false;
    stored_entries_ += S;
    next = by_next_.emplace(p, std::vector<double>(S, value_[p])).first;
  }
  for (std::size_t sn = first; sn < last; ++sn) next->second[sn] = value;
  return true;
}

std::vector<double> CassandraRewards::reduce(const std::vector<double>& transition,
                                             const std::vector<double>& observation, bool negate) const {
  const auto S = static_cast<std::size_t>(states_);
  const auto A = static_cast<std::size_t>(actions_);
  const auto Z = static_cast<std::size_t>(observations_);
  std::vector<double> reward(S * A, 0.0);
  for (std::size_t a = 0; a < A; ++a) {
    for (std::size_t s = 0; s < S; ++s) {
      const std::size_t p = a * S + s;
      const double* t_row = &transition[p * S];
      double r = value_[p];  // independent of (s', o): the value itself, not a sum that rounds it
      if (auto full = by_next_obs_.find(p); full != by_next_obs_.end()) {
        r = 0.0;
        for (std::size_t sn = 0; sn < S; ++sn) {
          const double* o_row = &observation[(a * S + sn) * Z];
          double expected = 0.0;
          for (std::size_t o = 0; o < Z; ++o) expected += o_row[o] * full->second[sn * Z + o];
          r += t_row[sn] * expected;
        }
      } else if (auto next = by_next_.find(p); next != by_next_.end()) {
        // Independent of o: O(.|s',a) is a distribution, so it sums out.
        r = 0.0;
        for (std::size_t sn = 0; sn < S; ++sn) r += t_row[sn] * next->second[sn];
      }
      reward[s * A + a] = negate ? -r : r;
    }
  }
  return reward;
}

}  // namespace sextant::io
