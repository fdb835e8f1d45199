# The qemu MPS2 AN500 board (Cortex-M7): start-up code, linker script, runtime
# stubs and the UART driver. Two runtimes share them:
#   sextant_mps2_an500_runtime       firmware image: failing _sbrk, no heap at all
#   sextant_mps2_an500_test_runtime  unit-test binaries: a heap for doctest
set(SEXTANT_MPS2_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld)

add_library(sextant_mps2_an500_board STATIC startup.cpp runtime_stubs.cpp cmsdk_uart.cpp)
target_include_directories(sextant_mps2_an500_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sextant_mps2_an500_board PRIVATE sextant_warnings sextant_embedded_flags)
# The vector table is forced in by the linker script (EXTERN); Reset_Handler,
# _init/_fini and __dso_handle are asked for by name so that they come from
# this library and not from newlib's defaults.
target_link_options(sextant_mps2_an500_board INTERFACE
  -T${SEXTANT_MPS2_LINKER_SCRIPT} -Wl,--undefined=Reset_Handler -Wl,--undefined=_init -Wl,--undefined=__dso_handle
  -Wl,-Map=$<TARGET_PROPERTY:NAME>.map)
set_target_properties(sextant_mps2_an500_board PROPERTIES INTERFACE_LINK_DEPENDS ${SEXTANT_MPS2_LINKER_SCRIPT})

# The firmware image's runtime: no_heap.cpp as an object so that its _sbrk
# always wins over librdimon's (and is garbage-collected when unused).
add_library(sextant_mps2_an500_runtime INTERFACE)
add_library(sextant_mps2_an500_no_heap OBJECT no_heap.cpp)
target_link_libraries(sextant_mps2_an500_no_heap PRIVATE sextant_warnings sextant_embedded_flags)
target_sources(sextant_mps2_an500_runtime INTERFACE $<TARGET_OBJECTS:sextant_mps2_an500_no_heap>)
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
