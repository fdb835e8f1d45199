#pragma once
// The firmware profile a board's image runs, chosen by the build: CMake's
// SEXTANT_FIRMWARE_APP and SEXTANT_FIRMWARE_PROFILE cache variables (set in
// each preset) define SEXTANT_FIRMWARE_HEADER (the application's profiles
// header), SEXTANT_FIRMWARE_TYPE (one profile in it) and
// SEXTANT_FIRMWARE_APP_NAME (the application's registered name); the images
// of the other registered applications (firmware/images.cmake) define them
// for theirs. A board's main.cpp includes this header and names
// firmware::ImageFirmware; it never names an application.
#include <string_view>

#include "sextant/firmware/link_runner.hpp"
#include "sextant/firmware/profile.hpp"
#include "sextant/link/messages.hpp"

#if !defined(SEXTANT_FIRMWARE_HEADER) || !defined(SEXTANT_FIRMWARE_TYPE) || !defined(SEXTANT_FIRMWARE_APP_NAME)
#error \
    "SEXTANT_FIRMWARE_HEADER, SEXTANT_FIRMWARE_TYPE and SEXTANT_FIRMWARE_APP_NAME: set by CMake (SEXTANT_FIRMWARE_APP, SEXTANT_FIRMWARE_PROFILE)"
#endif
#include SEXTANT_FIRMWARE_HEADER

namespace sextant::firmware {

using ImageFirmware = SEXTANT_FIRMWARE_TYPE;
// The name the application registered with (sextant_register_firmware_app),
// which the image announces in its hello_ack.
inline constexpr const char* kImageApplication = SEXTANT_FIRMWARE_APP_NAME;
// Both names travel in the hello_ack, which holds at most link::kMaxImageName
// characters each: a longer one would leave the image unnamed.
static_assert(std::char_traits<char>::length(kImageApplication) >= 1 &&
                  std::char_traits<char>::length(kImageApplication) <= link::kMaxImageName,
              "sextant_register_firmware_app: the application's name must have 1 to link::kMaxImageName characters");
static_assert(std::char_traits<char>::length(ImageFirmware::kName) >= 1 &&
                  std::char_traits<char>::length(ImageFirmware::kName) <= link::kMaxImageName,
              "kName: a firmware profile's name must have 1 to link::kMaxImageName characters");
static_assert(FirmwareProfile<ImageFirmware>, "SEXTANT_FIRMWARE_TYPE: not a firmware profile (firmware/profile.hpp)");
static_assert(settings_fit<ImageFirmware>());

}  // namespace sextant::firmware
