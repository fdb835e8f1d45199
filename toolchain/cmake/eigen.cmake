# Eigen is header-only. On the host we take Debian's package config; cross
# builds use the same headers by path (they are target-independent).
if(SEXTANT_TARGET STREQUAL "host")
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
else()
  find_path(SEXTANT_EIGEN_DIR Eigen/Core PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH REQUIRED)
  add_library(Eigen3::Eigen INTERFACE IMPORTED)
  set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${SEXTANT_EIGEN_DIR})
endif()
