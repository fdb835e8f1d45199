# Every tests/core/test_*.cpp is its own small binary linked against core only,
# so these are also the suites that run on the cross targets.
file(GLOB SEXTANT_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${SEXTANT_CORE_TESTS})
  get_filename_component(stem ${source} NAME_WE)
  sextant_add_test(core_${stem} SOURCES ${source} LIBS sextant_core LABELS core)
endforeach()
