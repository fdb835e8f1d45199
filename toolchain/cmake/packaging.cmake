# Sextant as a library for other projects, two ways (docs/packaging.md):
#
#   find_package(Sextant CONFIG REQUIRED)   after `cmake --install` of a build
#   add_subdirectory(path/to/sextant)       in the other project's tree
#
# Either way the libraries are named Sextant::<name>:
#   Sextant::core            the planner (no Eigen)
#   Sextant::infospace       the information-space decisions (Eigen)
#   Sextant::hal             the hardware interfaces (header-only)
#   Sextant::firmware        the mission application and the link protocol
#   Sextant::embedded_flags  no exceptions, no RTTI, no thread-safe statics
#   Sextant::warnings        the project's warnings (as errors) and its
#                            determinism flags (-ffp-contract=off, ...)
# and on a cortex-m7 build also
#   Sextant::mps2_an500_runtime  start-up code, linker script, runtime stubs
#                                and the failing _sbrk of a bare-metal image
#                                on qemu's mps2-an500 (no heap)
# Included by the top CMakeLists.txt after every room has defined its targets.
include(CMakePackageConfigHelpers)

# target:export name
set(SEXTANT_EXPORTED_TARGETS
  sextant_core:core
  sextant_infospace:infospace
  sextant_hal:hal
  sextant_firmware:firmware
  sextant_embedded_flags:embedded_flags
  sextant_warnings:warnings
)
if(SEXTANT_TARGET STREQUAL "cortex-m7")
  # The board library and the no-heap object are what the runtime is made of;
  # a consumer links the runtime.
  list(APPEND SEXTANT_EXPORTED_TARGETS
    sextant_mps2_an500_board:mps2_an500_board
    sextant_mps2_an500_no_heap:mps2_an500_no_heap
    sextant_mps2_an500_runtime:mps2_an500_runtime
  )
endif()

set(_sextant_install_targets)
foreach(entry IN LISTS SEXTANT_EXPORTED_TARGETS)
  string(REPLACE ":" ";" entry "${entry}")
  list(GET entry 0 target)
  list(GET entry 1 name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  # The same names in a tree that adds Sextant with add_subdirectory.
  add_library(Sextant::${name} ALIAS ${target})
  list(APPEND _sextant_install_targets ${target})
endforeach()

if(NOT SEXTANT_INSTALL)
  return()
endif()

set(SEXTANT_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Sextant)

install(TARGETS ${_sextant_install_targets} EXPORT SextantTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  OBJECTS DESTINATION ${CMAKE_INSTALL_LIBDIR}/sextant/objects)

# Headers. The information space's go with Sextant::infospace; each room's
# include/ folder is installed as it is, so include paths stay
# "sextant/<room>/<header>.hpp".
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN "infospace" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/sextant/infospace DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sextant
        FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/hal/include/ ${PROJECT_SOURCE_DIR}/firmware/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

if(SEXTANT_TARGET STREQUAL "cortex-m7")
  # The board's linker script, UART and timer headers, and the toolchain file with
  # the qemu wrapper it names, so that an image can be built and run from the
  # install tree alone.
  set(_board ${PROJECT_SOURCE_DIR}/firmware/boards/mps2_an500)
  install(FILES ${_board}/mps2_an500.ld ${_board}/cmsdk_uart.hpp ${_board}/cmsdk_timer.hpp ${_board}/semihost.hpp DESTINATION ${SEXTANT_MPS2_INSTALL_DIR})
  install(FILES ${PROJECT_SOURCE_DIR}/toolchain/cortex-m7.cmake ${PROJECT_SOURCE_DIR}/toolchain/cross-common.cmake
          DESTINATION ${CMAKE_INSTALL_DATADIR}/sextant/toolchain)
  install(PROGRAMS ${PROJECT_SOURCE_DIR}/toolchain/qemu-mps2-an500.sh
          DESTINATION ${CMAKE_INSTALL_DATADIR}/sextant/toolchain)
endif()

# Where this build found Eigen, for the package's own look-up (the cross
# builds have no Eigen package config: toolchain/cmake/eigen.cmake).
get_target_property(SEXTANT_EIGEN_INCLUDE_DIRS Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)

install(EXPORT SextantTargets NAMESPACE Sextant:: DESTINATION ${SEXTANT_CMAKE_INSTALL_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/SextantConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/SextantConfig.cmake INSTALL_DESTINATION ${SEXTANT_CMAKE_INSTALL_DIR})
# 0.x: every 0.y.z accepts every other until the interface is declared
# stable with 1.0. Not architecture-independent: the check on the pointer
# size keeps a host package away from a Cortex-M7 build and back.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/SextantConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/SextantConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/SextantConfigVersion.cmake
        DESTINATION ${SEXTANT_CMAKE_INSTALL_DIR})

# What `cmake --install` needs built, without building every test:
#   cmake --build BUILD --target sextant_package && cmake --install BUILD --prefix PREFIX
add_custom_target(sextant_package)
add_dependencies(sextant_package ${_sextant_install_targets})
