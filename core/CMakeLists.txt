# core/: the planner. Knows no hardware, no files, no clock; never allocates.
# Every .cpp under src/ belongs to it (one folder per component).
file(GLOB_RECURSE SEXTANT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sextant_core STATIC ${SEXTANT_CORE_SOURCES})
target_include_directories(sextant_core PUBLIC include)
target_link_libraries(sextant_core PUBLIC Eigen3::Eigen PRIVATE sextant_warnings sextant_embedded_flags)
