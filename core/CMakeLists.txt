# core/: the planner. Knows no hardware, no files, no clock; never allocates.
# Source lists are explicit (a new file is added here, sorted, one per line).
set(SEXTANT_CORE_SOURCES
  src/belief_ops.cpp
  src/exact_full.cpp
  src/panic.cpp
  src/pomdp/tabular_generative.cpp
  src/sparse/draws.cpp
  src/sparse/theorem3.cpp
  src/tabular_pomdp.cpp
)
# The beacon application's model and mission step. Kept apart so that the
# list goes away as a whole when the beacon application leaves core/.
set(SEXTANT_CORE_BEACON_SOURCES
  src/beacon/beacon_mission.cpp
  src/beacon/beacon_model.cpp
)
# The information-space decisions.
set(SEXTANT_INFOSPACE_SOURCES
  src/infospace/greedy_deploy.cpp
  src/infospace/marginals.cpp
  src/infospace/scoring.cpp
  src/infospace/sqrt_information.cpp
)

add_library(sextant_core STATIC ${SEXTANT_CORE_SOURCES} ${SEXTANT_CORE_BEACON_SOURCES} ${SEXTANT_INFOSPACE_SOURCES})
target_include_directories(sextant_core PUBLIC include)
target_link_libraries(sextant_core PUBLIC Eigen3::Eigen PRIVATE sextant_warnings sextant_embedded_flags)
