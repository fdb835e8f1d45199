// Compiles the header-only RockSample model under the embedded flags (no
// exceptions, no RTTI) on every target, for both standard maps.
#include "sextant/rocksample/rocksample_model.hpp"

namespace sextant::rocksample {

static_assert(model::GenerativeModel<RockSample78>);
static_assert(model::GenerativeModel<RockSample1111>);

}  // namespace sextant::rocksample
