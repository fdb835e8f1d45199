# RockSample(n, k) (Smith & Simmons 2004), the classic discrete benchmark with a
# long horizon (docs/rocksample.md). Header-only like Tiger, so the planners
# inline its hooks; the source file compiles the headers under the embedded
# flags and checks the concept for both standard maps.
add_library(sextant_app_rocksample STATIC src/rocksample_model.cpp)
target_include_directories(sextant_app_rocksample PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sextant_app_rocksample PUBLIC sextant_core sextant_firmware PRIVATE sextant_warnings
                      sextant_embedded_flags)
# Its firmware profile (firmware_profiles.hpp) flies RockSample(7, 8) with
# its tours on the generic model adapter, so the images of every board fly
# it (firmware/images.cmake).
sextant_register_firmware_app(rocksample
  LIBRARY sextant_app_rocksample
  HEADER "sextant/rocksample/firmware_profiles.hpp"
  PROFILES mcu=sextant::rocksample::McuFirmware)
