# Light-dark in two dimensions: a light band, a goal in the dark, a wall with
# a gap (docs/lightdark2d.md). Header-only like the 1-D problem, so the
# planners can inline its hooks; the source file compiles it under the
# embedded flags.
add_library(sextant_app_lightdark2d STATIC src/lightdark2d.cpp)
target_include_directories(sextant_app_lightdark2d PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sextant_app_lightdark2d PUBLIC sextant_core sextant_firmware PRIVATE sextant_warnings
                      sextant_embedded_flags)
# Its firmware profile (firmware_profiles.hpp) flies the model with its
# frontier policies on the generic model adapter, so the images of every
# board fly it (firmware/images.cmake).
sextant_register_firmware_app(lightdark2d
  LIBRARY sextant_app_lightdark2d
  HEADER "sextant/lightdark2d/firmware_profiles.hpp"
  PROFILES mcu=sextant::lightdark2d::McuFirmware)
