# Laser Tag: DESPOT's benchmark with an eight-beam laser, a large observation
# space (docs/laser-tag.md). The model is header-only but for its reading
# table, built at construction by portable arithmetic in the one source file,
# which also compiles the header under the embedded flags. Its firmware
# profile (firmware_profiles.hpp) runs it on the generic model adapter, so the
# images of every board fly it (firmware/images.cmake).
add_library(sextant_app_laser_tag STATIC src/laser_tag_model.cpp)
target_include_directories(sextant_app_laser_tag PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sextant_app_laser_tag PUBLIC sextant_core sextant_firmware PRIVATE sextant_warnings
                      sextant_embedded_flags)
sextant_register_firmware_app(laser_tag
  LIBRARY sextant_app_laser_tag
  HEADER "sextant/laser_tag/firmware_profiles.hpp"
  PROFILES mcu=sextant::laser_tag::McuFirmware)
