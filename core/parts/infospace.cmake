# Conservative information space and greedy beacon deployment (issue 5).
target_sources(sextant_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/infospace/sqrt_information.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/infospace/marginals.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/infospace/scoring.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/infospace/greedy_deploy.cpp
)
