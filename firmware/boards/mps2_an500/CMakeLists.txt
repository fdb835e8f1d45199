# The qemu MPS2 AN500 board (Cortex-M7): start-up code, linker script, runtime
# stubs, the UART driver and the timer driver. Two runtimes share them:
#   sextant_mps2_an500_runtime       firmware image: failing _sbrk, no heap at all
#   sextant_mps2_an500_test_runtime  unit-test binaries: a heap for doctest
# The first (with the board library, the no-heap object and the linker
# script) is installed as Sextant::mps2_an500_runtime (toolchain/cmake/packaging.cmake),
# so the paths below name both the source tree and the install tree.
set(SEXTANT_MPS2_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld)
# Where the install puts the linker script and the board's header.
set(SEXTANT_MPS2_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/sextant/mps2_an500 CACHE INTERNAL "")
set(SEXTANT_MPS2_INSTALLED_LINKER_SCRIPT $<INSTALL_PREFIX>/${SEXTANT_MPS2_INSTALL_DIR}/mps2_an500.ld)

add_library(sextant_mps2_an500_board STATIC startup.cpp runtime_stubs.cpp cmsdk_uart.cpp cmsdk_timer.cpp)
target_include_directories(sextant_mps2_an500_board PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${SEXTANT_MPS2_INSTALL_DIR}>)
# The timer driver is a hal::Counter32 (its header includes the HAL's).
target_link_libraries(sextant_mps2_an500_board PUBLIC sextant_hal PRIVATE sextant_warnings sextant_embedded_flags)
# The vector table is forced in by the linker script (EXTERN); Reset_Handler,
# _init/_fini and __dso_handle are asked for by name so that they come from
# this library and not from newlib's defaults.
target_link_options(sextant_mps2_an500_board INTERFACE
  $<BUILD_INTERFACE:-T${SEXTANT_MPS2_LINKER_SCRIPT}> $<INSTALL_INTERFACE:-T${SEXTANT_MPS2_INSTALLED_LINKER_SCRIPT}>
  -Wl,--undefined=Reset_Handler -Wl,--undefined=_init -Wl,--undefined=__dso_handle
  -Wl,-Map=$<TARGET_PROPERTY:NAME>.map)
set_target_properties(sextant_mps2_an500_board PROPERTIES INTERFACE_LINK_DEPENDS
  "$<BUILD_INTERFACE:${SEXTANT_MPS2_LINKER_SCRIPT}>;$<INSTALL_INTERFACE:${SEXTANT_MPS2_INSTALLED_LINKER_SCRIPT}>")

# The firmware image's runtime: no_heap.cpp as an object so that its _sbrk
# always wins over librdimon's (and is garbage-collected when unused).
add_library(sextant_mps2_an500_runtime INTERFACE)
add_library(sextant_mps2_an500_no_heap OBJECT no_heap.cpp)
target_link_libraries(sextant_mps2_an500_no_heap PRIVATE sextant_warnings sextant_embedded_flags)
# (An object library reaches only the targets that link it directly, so the
# objects are handed on as sources; installed, they name the imported copy.)
target_sources(sextant_mps2_an500_runtime INTERFACE
  $<BUILD_INTERFACE:$<TARGET_OBJECTS:sextant_mps2_an500_no_heap>>
  $<INSTALL_INTERFACE:$<TARGET_OBJECTS:Sextant::mps2_an500_no_heap>>)
target_link_libraries(sextant_mps2_an500_runtime INTERFACE sextant_mps2_an500_board)

# The unit tests' runtime (doctest allocates; exceptions stay on for doctest).
add_library(sextant_mps2_an500_test_heap STATIC test_heap.cpp)
target_link_libraries(sextant_mps2_an500_test_heap PRIVATE sextant_warnings)
add_library(sextant_mps2_an500_test_runtime INTERFACE)
target_link_libraries(sextant_mps2_an500_test_runtime INTERFACE sextant_mps2_an500_test_heap sextant_mps2_an500_board)
target_link_options(sextant_mps2_an500_test_runtime INTERFACE -Wl,--undefined=_sbrk)
# doctest on newlib: no threads, no POSIX signals.
target_compile_definitions(sextant_mps2_an500_test_runtime INTERFACE
  DOCTEST_CONFIG_NO_MULTITHREADING DOCTEST_CONFIG_NO_POSIX_SIGNALS
  # For tests that scale their problem sizes down on the MCU (docs/targets.md).
  SEXTANT_TEST_ON_MCU=1)
