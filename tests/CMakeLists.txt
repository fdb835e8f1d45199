# tests/: one small doctest binary per component (PX4 style), each registered
# with ctest. On cross builds ctest runs them through the emulator
# (CMAKE_CROSSCOMPILING_EMULATOR, set by the toolchain files).
find_path(SEXTANT_DOCTEST_DIR doctest/doctest.h PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)

add_library(sextant_test_support STATIC support/doctest_main.cpp support/alloc_guard.cpp)
target_include_directories(sextant_test_support PUBLIC support ${SEXTANT_DOCTEST_DIR})
# The beacon application is the planners' continuous test model as well.
target_link_libraries(sextant_test_support PUBLIC sextant_core sextant_app_beacon sextant_heap_count PRIVATE sextant_warnings)
# Cross targets: the board runtime of test binaries (start-up code, linker
# script, doctest's heap), defined by firmware/ when the target needs one.
if(TARGET sextant_test_board)
  target_link_libraries(sextant_test_support PUBLIC sextant_test_board)
endif()

# sextant_add_test(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l])
function(sextant_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE sextant_test_support sextant_warnings ${ARG_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  if(ARG_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()

# Each room's tests register themselves in their folder's CMakeLists.txt.
add_subdirectory(core)
if(SEXTANT_TARGET STREQUAL "host")
  add_subdirectory(sim_host)
endif()
foreach(room hal firmware embedded apps cli targets)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()
