# Particle-belief sparse sampling, the beacon model, the tabular generative model (issue 3).
target_sources(sextant_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sparse/theorem3.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/beacon/beacon_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/beacon/beacon_mission.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/pomdp/tabular_generative.cpp
)
