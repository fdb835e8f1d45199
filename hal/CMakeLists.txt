# hal/: interfaces only, plus the empty implementation for tests.
add_library(sextant_hal INTERFACE)
target_include_directories(sextant_hal INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sextant_hal INTERFACE sextant_core)
