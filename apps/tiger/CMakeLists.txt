# Tiger: the smallest model of the interface (docs/adding-a-model.md). The
# model is header-only so the planners can inline its hooks; the one source
# file compiles the header under the embedded flags and checks the concept.
# Its firmware profile (firmware_profiles.hpp) runs it on the generic model
# adapter, so the images of every board fly it (firmware/images.cmake).
add_library(sextant_app_tiger STATIC src/tiger_model.cpp)
target_include_directories(sextant_app_tiger PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sextant_app_tiger PUBLIC sextant_core sextant_firmware PRIVATE sextant_warnings
                      sextant_embedded_flags)
sextant_register_firmware_app(tiger
  LIBRARY sextant_app_tiger
  HEADER "sextant/tiger/firmware_profiles.hpp"
  PROFILES mcu=sextant::tiger::McuFirmware)
