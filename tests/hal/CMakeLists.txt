# hal/: the interfaces' helpers and the empty board. Linked against hal (and so
# core) only, so these also run on the cross targets.
file(GLOB SEXTANT_HAL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${SEXTANT_HAL_TESTS})
  get_filename_component(stem ${source} NAME_WE)
  sextant_add_test(hal_${stem} SOURCES ${source} LIBS sextant_hal LABELS hal)
endforeach()
