# sim_host/: the host simulator (one more board), file formats, the `sextant`
# command line, reports and plots. Host-only libraries live here and nowhere else.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG QUIET)

file(GLOB SEXTANT_HOST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planning/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM SEXTANT_HOST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)

add_library(sextant_host STATIC ${SEXTANT_HOST_SOURCES})
target_include_directories(sextant_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(sextant_host PUBLIC sextant_core sextant_hal sextant_firmware sextant_app_tiger sextant_heap_count
                      nlohmann_json::nlohmann_json PRIVATE sextant_warnings)
if(TARGET CLI11::CLI11)
  target_link_libraries(sextant_host PUBLIC CLI11::CLI11)
endif()

add_executable(sextant cli/main.cpp)
target_link_libraries(sextant PRIVATE sextant_host sextant_warnings)
# The binary sits at the top of the build tree, where the README says it is.
set_target_properties(sextant PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
