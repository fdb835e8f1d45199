# core/: the planner. Knows no hardware, no files, no clock; never allocates.
# Two libraries, both compiled under the embedded flags:
#   sextant_core       everything but the information space; needs no Eigen
#   sextant_infospace  the information-space decisions (src/infospace/,
#                      include/sextant/infospace/), the one part that uses Eigen
# Source lists are explicit (a new file is added here, sorted, one per line).
set(SEXTANT_CORE_SOURCES
  src/belief_ops.cpp
  src/exact_full.cpp
  src/panic.cpp
  src/pomdp/tabular_generative.cpp
  src/sparse/draws.cpp
  src/sparse/mean_bounds.cpp
  src/sparse/theorem3.cpp
  src/tabular_pomdp.cpp
)
set(SEXTANT_INFOSPACE_SOURCES
  src/infospace/greedy_deploy.cpp
  src/infospace/marginals.cpp
  src/infospace/scoring.cpp
  src/infospace/sqrt_information.cpp
)

add_library(sextant_core STATIC ${SEXTANT_CORE_SOURCES})
target_include_directories(sextant_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sextant_core PRIVATE sextant_warnings sextant_embedded_flags)

add_library(sextant_infospace STATIC ${SEXTANT_INFOSPACE_SOURCES})
target_link_libraries(sextant_infospace PUBLIC sextant_core Eigen3::Eigen
                      PRIVATE sextant_warnings sextant_embedded_flags)
