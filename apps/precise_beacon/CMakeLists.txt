# Precise beacon navigation: a beacon mission in which localisation decides
# the outcome (docs/precise-beacon.md). The model's hooks are inline in its
# header so the planners can inline them; the source file holds the frontier
# value and compiles the header under the embedded flags.
add_library(sextant_app_precise_beacon STATIC src/precise_beacon_model.cpp)
target_include_directories(sextant_app_precise_beacon
                           PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sextant_app_precise_beacon PUBLIC sextant_core sextant_firmware PRIVATE sextant_warnings
                      sextant_embedded_flags)
# Its firmware profile (firmware_profiles.hpp) flies it on the generic model
# adapter, so the images of every board fly it (firmware/images.cmake).
sextant_register_firmware_app(precise_beacon
  LIBRARY sextant_app_precise_beacon
  HEADER "sextant/precise_beacon/firmware_profiles.hpp"
  PROFILES mcu=sextant::precise_beacon::McuFirmware)
