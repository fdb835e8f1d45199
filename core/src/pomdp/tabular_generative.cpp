#include "sextant/pomdp/tabular_generative.hpp"

#include <cmath>
#include <limits>

#include "sextant/model/batch.hpp"

namespace sextant {

static_assert(model::GenerativeModel<TabularGenerative>);

TabularGenerative::Sizes TabularGenerative::sizes(const TabularPomdp& m) {
  const auto S = static_cast<std::size_t>(m.num_states);
  const auto A = static_cast<std::size_t>(m.num_actions);
  const auto Z = static_cast<std::size_t>(m.num_observations);
  Sizes s;
  s.alias_entries = A * S * S + A * S * Z;
  s.log_observation = A * S * Z;
  s.scratch_indices = S > Z ? S : Z;
  s.scratch_values = s.scratch_indices;
  return s;
}

void build_alias_row(std::span<const double> p, std::span<AliasEntry> out, std::span<std::uint32_t> idx,
                     std::span<double> scaled) {
  const std::size_t n = p.size();
  double total = 0.0;
  for (double v : p) total += v;
  // Two stacks in one array: the small entries (< 1) grow from the front, the
  // large ones from the back; together they never hold more than n.
  std::size_t small = 0, large = n;
  for (std::size_t i = 0; i < n; ++i) {
    scaled[i] = p[i] * static_cast<double>(n) / total;
    if (scaled[i] < 1.0) {
      idx[small++] = static_cast<std::uint32_t>(i);
    } else {
      idx[--large] = static_cast<std::uint32_t>(i);
    }
  }
  while (small > 0 && large < n) {
    const std::uint32_t s = idx[--small];
    const std::uint32_t l = idx[large];
    const double t = std::ldexp(scaled[s], 32);
    out[s].threshold = t >= 4294967295.0 ? 0xFFFFFFFEu : static_cast<std::uint32_t>(t);
    out[s].alias = l;
    scaled[l] = (scaled[l] + scaled[s]) - 1.0;
    if (scaled[l] < 1.0) {
      ++large;
      idx[small++] = l;
    }
  }
  // What remains keeps itself (probability one up to rounding).
  for (std::size_t i = 0; i < small; ++i) out[idx[i]] = {0xFFFFFFFFu, idx[i]};
  for (std::size_t i = large; i < n; ++i) out[idx[i]] = {0xFFFFFFFFu, idx[i]};
}

Status TabularGenerative::build(const TabularPomdp& m, std::span<AliasEntry> alias, std::span<double> log_obs,
                                std::span<std::uint32_t> scratch_indices, std::span<double> scratch_values) {
  if (validate(m) != Status::ok) return Status::invalid_argument;
  const Sizes need = sizes(m);
  if (alias.size() < need.alias_entries || log_obs.size() < need.log_observation ||
      scratch_indices.size() < need.scratch_indices || scratch_values.size() < need.scratch_values) {
    return Status::invalid_argument;
  }
  const auto S = static_cast<std::size_t>(m.num_states);
  const auto Z = static_cast<std::size_t>(m.num_observations);
  model_ = m;
  observation_offset_ = static_cast<std::size_t>(m.num_actions) * S * S;
  for (int a = 0; a < m.num_actions; ++a) {
    for (int s = 0; s < m.num_states; ++s) {
      const std::size_t row = static_cast<std::size_t>(a) * S + static_cast<std::size_t>(s);
      build_alias_row(m.transition_row(a, s), alias.subspan(row * S, S), scratch_indices, scratch_values);
      build_alias_row(m.observation_row(a, s), alias.subspan(observation_offset_ + row * Z, Z), scratch_indices,
                      scratch_values);
      const std::span<const double> o = m.observation_row(a, s);
      for (std::size_t z = 0; z < Z; ++z) {
        log_obs[(static_cast<std::size_t>(a) * Z + z) * S + static_cast<std::size_t>(s)] =
            o[z] > 0.0 ? std::log(o[z]) : -std::numeric_limits<double>::infinity();
      }
    }
  }
  alias_ = alias.first(need.alias_entries);
  log_observation_ = log_obs.first(need.log_observation);
  state_only_ = true;
  for (int s = 0; s < m.num_states && state_only_; ++s) {
    for (int a = 1; a < m.num_actions; ++a) {
      if (m.R(s, a) < m.R(s, 0) || m.R(s, a) > m.R(s, 0)) {
        state_only_ = false;
        break;
      }
    }
  }
  max_abs_reward_ = m.max_abs_reward();
  return Status::ok;
}

}  // namespace sextant
