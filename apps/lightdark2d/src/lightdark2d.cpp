// Compiles the header-only LightDark2D and its variants under the embedded
// flags (no exceptions, no RTTI) and checks them against the model concepts.
#include "sextant/lightdark2d/lightdark2d.hpp"

#include <type_traits>

#include "sextant/lightdark2d/firmware_profiles.hpp"
#include "sextant/lightdark2d/frontier_policies.hpp"
#include "sextant/model/knowledge.hpp"

namespace sextant::lightdark2d {

static_assert(model::GenerativeModel<LightDark2D>);
static_assert(model::GenerativeModel<LightDark2DWithTerminalValue>);
static_assert(model::HasTerminalValue<LightDark2DWithTerminalValue>);
static_assert(model::GenerativeModel<LightDark2DWithFrontierPolicies>);
static_assert(model::HasFrontierPolicies<LightDark2DWithFrontierPolicies>);
static_assert(LightDark2DWithFrontierPolicies::frontier_policy_count() <= model::kMaxFrontierPolicies);
// No padding: the planners compare states and readings byte for byte.
static_assert(sizeof(State) == 2 * sizeof(double) + 2 * sizeof(std::int32_t));
static_assert(sizeof(Observation) == 2 * sizeof(double) + 2 * sizeof(std::int32_t));
static_assert(std::is_trivially_copyable_v<State> && std::is_trivially_copyable_v<Observation>);

}  // namespace sextant::lightdark2d
