# firmware/: the mission application (sense -> filter -> plan -> act -> report)
# written against hal/ and core/, and one folder per board.
# Source lists are explicit (a new file is added here, sorted, one per line).
set(SEXTANT_FIRMWARE_SOURCES
  src/link/crc16.cpp
  src/link/frame.cpp
  src/link/link_board.cpp
  src/link/messages.cpp
  src/mission/mission_config.cpp
  src/mission/reading_gate.cpp
)
add_library(sextant_firmware STATIC ${SEXTANT_FIRMWARE_SOURCES})
target_include_directories(sextant_firmware PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sextant_firmware PUBLIC sextant_hal sextant_core PRIVATE sextant_warnings sextant_embedded_flags)

if(SEXTANT_TARGET STREQUAL "cortex-m7")
  add_subdirectory(boards/mps2_an500)
  # tests/ links this into every test binary of the cross build.
  add_library(sextant_test_board INTERFACE)
  target_link_libraries(sextant_test_board INTERFACE sextant_mps2_an500_test_runtime)
endif()

# The firmware images: the mission application on each board, the link on the
# board's byte stream. Linux (the aarch64 onboard computer; also built on the
# host for quick PIL runs): stdin/stdout. Cortex-M7: UART0 of the mps2-an500.
if(SEXTANT_TARGET STREQUAL "cortex-m7")
  add_executable(sextant_firmware_mps2_an500 boards/mps2_an500/main.cpp)
  target_link_libraries(sextant_firmware_mps2_an500 PRIVATE sextant_firmware sextant_mps2_an500_runtime
                        sextant_warnings sextant_embedded_flags)
  set_target_properties(sextant_firmware_mps2_an500 PROPERTIES SUFFIX ".elf")
  # The MCU profile must fit a part with 512 KiB of RAM: the linker checks
  # .data + .bss + a 32 KiB stack reserve against it (mps2_an500.ld). The
  # stack actually used is printed when the image exits (size report test).
  set(SEXTANT_MCU_RAM_BUDGET 524288 CACHE STRING "RAM of the MCU the firmware image must fit (bytes)")
  set(SEXTANT_MCU_STACK_RESERVE 32768 CACHE STRING "Stack reserve of the firmware image (bytes)")
  target_link_options(sextant_firmware_mps2_an500 PRIVATE -Wl,--defsym=__ram_budget=${SEXTANT_MCU_RAM_BUDGET}
                      -Wl,--defsym=__stack_size=${SEXTANT_MCU_STACK_RESERVE})
  # The size report (text, data, bss) after every link.
  add_custom_command(TARGET sextant_firmware_mps2_an500 POST_BUILD
    COMMAND arm-none-eabi-size $<TARGET_FILE:sextant_firmware_mps2_an500> VERBATIM)
else()
  add_executable(sextant_firmware_linux boards/linux_aarch64/main.cpp)
  target_link_libraries(sextant_firmware_linux PRIVATE sextant_firmware sextant_warnings sextant_embedded_flags)
endif()
