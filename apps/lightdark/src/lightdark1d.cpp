// Compiles the header-only LightDark1D under the embedded flags (no
// exceptions, no RTTI) and checks it against the model concept there.
#include "sextant/lightdark/lightdark1d.hpp"
#include "sextant/model/knowledge.hpp"

namespace sextant::lightdark {

static_assert(model::GenerativeModel<LightDark1D>);
static_assert(model::GenerativeModel<LightDark1DWithTerminalValue>);
static_assert(model::HasTerminalValue<LightDark1DWithTerminalValue>);
static_assert(model::HasTerminalValueRange<LightDark1DWithTerminalValue>);

}  // namespace sextant::lightdark
// The firmware profile too: the images compile it under the same flags.
#include "sextant/lightdark/firmware_profiles.hpp"
