// Compiles the header-only Tiger model under the embedded flags (no
// exceptions, no RTTI) on every target, so a change that needs either fails
// this library's build rather than a user's. The concept is checked in the
// header itself.
#include "sextant/tiger/tiger_model.hpp"
// The firmware profile too: the images compile it under the same flags.
#include "sextant/tiger/firmware_profiles.hpp"
