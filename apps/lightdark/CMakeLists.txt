# Light-dark: the one-dimensional information-gathering problem of
# POMDPModels.jl (docs/lightdark.md). Header-only like Tiger, so the planners
# can inline its hooks; the source file compiles it under the embedded flags.
# Its firmware profile (firmware_profiles.hpp) runs it on the generic model
# adapter, so the images of every board fly it (firmware/images.cmake).
add_library(sextant_app_lightdark STATIC src/lightdark1d.cpp)
target_include_directories(sextant_app_lightdark PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sextant_app_lightdark PUBLIC sextant_core sextant_firmware PRIVATE sextant_warnings
                      sextant_embedded_flags)
sextant_register_firmware_app(lightdark
  LIBRARY sextant_app_lightdark
  HEADER "sextant/lightdark/firmware_profiles.hpp"
  PROFILES mcu=sextant::lightdark::McuFirmware)
