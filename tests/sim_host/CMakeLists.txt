# Host-only suites: file formats, simulator, reports. Linked against sim_host.
file(GLOB SEXTANT_HOST_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${SEXTANT_HOST_TESTS})
  get_filename_component(stem ${source} NAME_WE)
  sextant_add_test(host_${stem} SOURCES ${source} LIBS sextant_host LABELS host)
  target_compile_definitions(host_${stem} PRIVATE SEXTANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
