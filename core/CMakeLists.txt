# core/: the planner. Knows no hardware, no files, no clock; never allocates.
add_library(sextant_core STATIC
  src/panic.cpp
  src/tabular_pomdp.cpp
)
target_include_directories(sextant_core PUBLIC include)
target_link_libraries(sextant_core PUBLIC Eigen3::Eigen PRIVATE sextant_warnings sextant_embedded_flags)

# Later issues append their sources here with target_sources(sextant_core ...)
# from the files below, one per component, so parallel work does not collide.
file(GLOB SEXTANT_CORE_PARTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parts/*.cmake)
foreach(part ${SEXTANT_CORE_PARTS})
  include(${part})
endforeach()
