// Compiles the header-only RockSample model and its tours under the embedded
// flags (no exceptions, no RTTI) on every target, for both standard maps.
#include "sextant/rocksample/rocksample_model.hpp"
#include "sextant/rocksample/firmware_profiles.hpp"
#include "sextant/rocksample/tour_family.hpp"

namespace sextant::rocksample {

static_assert(model::GenerativeModel<RockSample78>);
static_assert(model::GenerativeModel<RockSample1111>);
static_assert(model::GenerativeModel<RockSample78Tours>);
static_assert(model::HasFrontierFamily<RockSample1111Tours>);
static_assert(model::HasTerminalValueRange<RockSample78>);

// Instantiated, so that the embedded build and clang-tidy see every member.
template class RockSampleWithTours<8>;
template class RockSampleWithTours<11>;

}  // namespace sextant::rocksample
