#pragma once
// The particle-belief planners by name: the one table every command that
// picks a planner reads (`plan`, `run`, `bench`, the simulated board), and
// the dispatch from a name to the planner's type.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sextant/sparse/full_planner.hpp"

namespace sextant::planning {

enum class SparsePlanner { full, adaptive, focused };

struct SparsePlannerInfo {
  std::string_view name;
  SparsePlanner kind;
  std::string_view summary;
};

std::span<const SparsePlannerInfo> sparse_planners();
// nullopt for a name not in the table.
std::optional<SparsePlanner> find_sparse_planner(std::string_view name);
std::string_view name_of(SparsePlanner kind);
// The names, for a command line's list of accepted values.
std::vector<std::string> sparse_planner_names();
// The same names as one line ("full, adaptive"), for messages.
std::string sparse_planner_list();

template <typename Model, typename Profile, SparsePlanner Kind>
struct SparsePlannerType;
template <typename Model, typename Profile>
struct SparsePlannerType<Model, Profile, SparsePlanner::full> {
  using type = sparse::FullSparsePlanner<Model, Profile>;
};
template <typename Model, typename Profile>
struct SparsePlannerType<Model, Profile, SparsePlanner::adaptive> {
  using type = sparse::AdaptiveSparsePlanner<Model, Profile>;
};
template <typename Model, typename Profile>
struct SparsePlannerType<Model, Profile, SparsePlanner::focused> {
  using type = sparse::FocusedSparsePlanner<Model, Profile>;
};

// Calls `f.template operator()<Planner>()` with the planner type that `kind`
// names, for this model and profile; returns what it returns.
template <typename Model, typename Profile, typename F>
decltype(auto) with_sparse_planner(SparsePlanner kind, F&& f) {
  switch (kind) {
    case SparsePlanner::full:
      return f.template operator()<typename SparsePlannerType<Model, Profile, SparsePlanner::full>::type>();
    case SparsePlanner::focused:
      return f.template operator()<typename SparsePlannerType<Model, Profile, SparsePlanner::focused>::type>();
    case SparsePlanner::adaptive: break;
  }
  return f.template operator()<typename SparsePlannerType<Model, Profile, SparsePlanner::adaptive>::type>();
}

}  // namespace sextant::planning
