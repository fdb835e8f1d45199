#pragma once
// The particle-belief planners by name: the one table that everything picking
// a planner reads (`plan`, `run`, `bench`, the simulated board, a board that
// names its planner in a build setting), and the dispatch from a name to the
// planner's type for a model and a profile. constexpr and heap-free, so a
// firmware may use it too.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sextant/sparse/full_planner.hpp"

namespace sextant::sparse {

enum class PlannerKind : std::uint8_t { full, adaptive, focused };

struct PlannerInfo {
  std::string_view name;
  PlannerKind kind;
  std::string_view summary;
};

inline constexpr std::array<PlannerInfo, 3> kPlanners = {{
    {"full", PlannerKind::full, "sparse sampling on the whole tree: estimates, no certificate"},
    {"adaptive", PlannerKind::adaptive,
     "the adaptive observation topology: certified bounds, refined until one action wins"},
    {"focused", PlannerKind::focused,
     "best-first on a lazily grown tree: bounds on the full planner's values on the same samples"},
}};

// nullopt for a name not in the table.
constexpr std::optional<PlannerKind> find_planner(std::string_view name) {
  for (const PlannerInfo& p : kPlanners) {
    if (p.name == name) return p.kind;
  }
  return std::nullopt;
}

constexpr std::string_view name_of(PlannerKind kind) {
  for (const PlannerInfo& p : kPlanners) {
    if (p.kind == kind) return p.name;
  }
  return "unknown";
}

template <typename Model, typename Profile, PlannerKind Kind>
struct PlannerOf;
template <typename Model, typename Profile>
struct PlannerOf<Model, Profile, PlannerKind::full> {
  using type = FullSparsePlanner<Model, Profile>;
};
template <typename Model, typename Profile>
struct PlannerOf<Model, Profile, PlannerKind::adaptive> {
  using type = AdaptiveSparsePlanner<Model, Profile>;
};
template <typename Model, typename Profile>
struct PlannerOf<Model, Profile, PlannerKind::focused> {
  using type = FocusedSparsePlanner<Model, Profile>;
};

// Calls `f.template operator()<Planner>()` with the planner type that `kind`
// names, for this model and profile; returns what it returns.
template <typename Model, typename Profile, typename F>
decltype(auto) with_planner(PlannerKind kind, F&& f) {
  switch (kind) {
    case PlannerKind::full: return f.template operator()<typename PlannerOf<Model, Profile, PlannerKind::full>::type>();
    case PlannerKind::focused:
      return f.template operator()<typename PlannerOf<Model, Profile, PlannerKind::focused>::type>();
    case PlannerKind::adaptive: break;
  }
  return f.template operator()<typename PlannerOf<Model, Profile, PlannerKind::adaptive>::type>();
}

}  // namespace sextant::sparse
