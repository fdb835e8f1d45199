# A project that uses Sextant as an installed package: a model of its own
# (model/), planned with Sextant's sparse-sampling planners and flown on its
# mission loop, for the host or as a bare-metal Cortex-M7 image. Not part of Sextant's build.
#
# Host, against a package installed to PREFIX:
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build/consumer && build/consumer/corridor_door
# Cortex-M7, against a package built with the cortex-m7 preset and installed
# to M7PREFIX (the package brings the toolchain file and the qemu wrapper):
#   cmake -S examples/consumer -B build/consumer-m7 \
#     -DCMAKE_TOOLCHAIN_FILE=M7PREFIX/share/sextant/toolchain/cortex-m7.cmake \
#     -DSextant_DIR=M7PREFIX/lib/cmake/Sextant
#   cmake --build build/consumer-m7
#   M7PREFIX/share/sextant/toolchain/qemu-mps2-an500.sh build/consumer-m7/corridor_door.elf
# (Sextant_DIR rather than CMAKE_PREFIX_PATH: the toolchain file confines
# package searches to the target's root.) toolchain/consumer-check.sh does
# all of this.
#
# With -DCONSUMER_SEXTANT_SOURCE_DIR=path/to/sextant the same project adds
# Sextant's source tree with add_subdirectory instead, with the same target
# names.
cmake_minimum_required(VERSION 3.22)
project(sextant_consumer VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(CONSUMER_SEXTANT_SOURCE_DIR "" CACHE PATH "Sextant's source tree (empty: find the installed package)")
if(CONSUMER_SEXTANT_SOURCE_DIR)
  add_subdirectory(${CONSUMER_SEXTANT_SOURCE_DIR} sextant)
  set(Sextant_TARGET ${SEXTANT_TARGET})
else()
  find_package(Sextant 0.1 CONFIG REQUIRED)
endif()
message(STATUS "Sextant for ${Sextant_TARGET}")

add_subdirectory(model)

add_executable(corridor_door src/main.cpp)
target_link_libraries(corridor_door PRIVATE corridor_model Sextant::firmware Sextant::core Sextant::embedded_flags
                      Sextant::warnings)
if(Sextant_TARGET STREQUAL "cortex-m7")
  # The board's start-up code, linker script and failing _sbrk; the console
  # is semihosting. The image must fit the RAM budget Sextant's own firmware
  # image is held to (512 KiB for data, bss and a 64 KiB stack).
  target_sources(corridor_door PRIVATE src/console_semihost.cpp)
  target_link_libraries(corridor_door PRIVATE Sextant::mps2_an500_runtime)
  target_link_options(corridor_door PRIVATE -Wl,--defsym=__ram_budget=524288 -Wl,--defsym=__stack_size=65536)
  set_target_properties(corridor_door PROPERTIES SUFFIX ".elf")
else()
  target_sources(corridor_door PRIVATE src/console_host.cpp)
endif()
