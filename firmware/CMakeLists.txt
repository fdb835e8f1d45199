# firmware/: the mission application (sense -> filter -> plan -> act -> report)
# written against hal/ and core/, and one folder per board.
file(GLOB SEXTANT_FIRMWARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(SEXTANT_FIRMWARE_SOURCES)
  add_library(sextant_firmware STATIC ${SEXTANT_FIRMWARE_SOURCES})
  target_include_directories(sextant_firmware PUBLIC include)
  target_link_libraries(sextant_firmware PUBLIC sextant_hal sextant_core PRIVATE sextant_warnings sextant_embedded_flags)
else()
  add_library(sextant_firmware INTERFACE)
  target_include_directories(sextant_firmware INTERFACE include)
  target_link_libraries(sextant_firmware INTERFACE sextant_hal sextant_core)
endif()

if(SEXTANT_TARGET STREQUAL "cortex-m7")
  add_subdirectory(boards/mps2_an500)
  # tests/ links this into every test binary of the cross build.
  add_library(sextant_test_board INTERFACE)
  target_link_libraries(sextant_test_board INTERFACE sextant_mps2_an500_test_runtime)
endif()
