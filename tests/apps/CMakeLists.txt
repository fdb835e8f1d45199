# apps/: the application models (apps/<name>/). test_<name>*.cpp links
# sextant_app_<name> (and so core) only, so these also run on the cross
# targets.
file(GLOB SEXTANT_APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${SEXTANT_APP_TESTS})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "^test_([a-z0-9]+).*$" "\\1" app ${stem})
  # An application whose name has two words (precise_beacon): the longer name
  # when such a library exists.
  string(REGEX REPLACE "^test_([a-z0-9]+_[a-z0-9]+).*$" "\\1" app2 ${stem})
  if(TARGET sextant_app_${app2})
    set(app ${app2})
  endif()
  sextant_add_test(apps_${stem} SOURCES ${source} LIBS sextant_app_${app} LABELS apps)
endforeach()
