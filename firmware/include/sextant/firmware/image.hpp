#pragma once
// The firmware profile a board's image runs, chosen by the build: CMake's
// SEXTANT_FIRMWARE_APP and SEXTANT_FIRMWARE_PROFILE cache variables (set in
// each preset) define SEXTANT_FIRMWARE_HEADER (the application's profiles
// header) and SEXTANT_FIRMWARE_TYPE (one profile in it). A board's main.cpp
// includes this header and names firmware::ImageFirmware; it never names an
// application.
#include "sextant/firmware/link_runner.hpp"
#include "sextant/firmware/profile.hpp"

#if !defined(SEXTANT_FIRMWARE_HEADER) || !defined(SEXTANT_FIRMWARE_TYPE)
#error \
    "SEXTANT_FIRMWARE_HEADER and SEXTANT_FIRMWARE_TYPE: set by CMake (SEXTANT_FIRMWARE_APP, SEXTANT_FIRMWARE_PROFILE)"
#endif
#include SEXTANT_FIRMWARE_HEADER

namespace sextant::firmware {

using ImageFirmware = SEXTANT_FIRMWARE_TYPE;
static_assert(FirmwareProfile<ImageFirmware>, "SEXTANT_FIRMWARE_TYPE: not a firmware profile (firmware/profile.hpp)");
static_assert(settings_fit<ImageFirmware>());

}  // namespace sextant::firmware
