# Sextant: an online POMDP planner for robots with fixed memory and no heap.
# Rooms (docs/architecture.md), where A -> B means A depends on B:
#   sim_host -> apps -> firmware -> hal -> core
# apps/ are the applications (models, their mission adapters and simulated
# worlds); the firmware images run one of them. tests/ cover each room.
cmake_minimum_required(VERSION 3.22)
project(sextant VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# host | aarch64 | cortex-m7. The cross toolchain files in toolchain/ set it.
set(SEXTANT_TARGET "host" CACHE STRING "Target the build is for")
# What the firmware images run (firmware/images.cmake): an application and one
# of its firmware profiles. Every preset names both.
set(SEXTANT_FIRMWARE_APP "beacon" CACHE STRING "Application the firmware images run")
set(SEXTANT_FIRMWARE_PROFILE "mcu" CACHE STRING "Firmware profile of that application the images run")
option(SEXTANT_SANITIZE "Build with AddressSanitizer and UBSan (host only)" OFF)
# Another project may add Sextant with add_subdirectory (docs/packaging.md):
# then only the libraries are built, and nothing is installed unless asked.
option(SEXTANT_BUILD_TOOLS_AND_TESTS "Build sim_host, the sextant command line and the tests" ${PROJECT_IS_TOP_LEVEL})
option(SEXTANT_INSTALL "Install the libraries, headers and package files (cmake --install)" ${PROJECT_IS_TOP_LEVEL})

include(GNUInstallDirs)
include(toolchain/cmake/flags.cmake)
include(toolchain/cmake/eigen.cmake)
include(toolchain/cmake/firmware_apps.cmake)

add_subdirectory(core)
add_subdirectory(hal)
add_subdirectory(firmware)
add_subdirectory(heap_count)
if(SEXTANT_TARGET STREQUAL "host")
  add_subdirectory(sim_host/io)
endif()
add_subdirectory(apps)
include(firmware/images.cmake)
if(SEXTANT_BUILD_TOOLS_AND_TESTS)
  enable_testing()
  if(SEXTANT_TARGET STREQUAL "host")
    add_subdirectory(sim_host)
  endif()
  add_subdirectory(tests)
endif()

# Sextant::<name> targets, install rules and the package files.
include(toolchain/cmake/packaging.cmake)
