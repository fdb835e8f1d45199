# The firmware images: the mission loop on each board, with the link on the
# board's byte stream, running one application's firmware profile. Which one
# is a build choice (each preset sets both; docs/targets.md):
#   SEXTANT_FIRMWARE_APP      an application that registered itself with
#                             sextant_register_firmware_app (apps/*/CMakeLists.txt)
#   SEXTANT_FIRMWARE_PROFILE  one of its profiles (e.g. mcu, default)
# Linux (the aarch64 onboard computer; also built on the host for quick PIL
# runs): stdin/stdout. Cortex-M7: UART0 of the mps2-an500.
# (Both cache variables are declared, with their defaults, in the top-level CMakeLists.txt.)

get_property(_app_library GLOBAL PROPERTY SEXTANT_FIRMWARE_APP_${SEXTANT_FIRMWARE_APP}_LIBRARY)
get_property(_app_header GLOBAL PROPERTY SEXTANT_FIRMWARE_APP_${SEXTANT_FIRMWARE_APP}_HEADER)
get_property(_app_type GLOBAL PROPERTY SEXTANT_FIRMWARE_APP_${SEXTANT_FIRMWARE_APP}_PROFILE_${SEXTANT_FIRMWARE_PROFILE})
get_property(_apps GLOBAL PROPERTY SEXTANT_FIRMWARE_APPS)
if(NOT _app_library)
  message(FATAL_ERROR "SEXTANT_FIRMWARE_APP=${SEXTANT_FIRMWARE_APP}: no such application (registered: ${_apps})")
endif()
if(NOT _app_type)
  get_property(_profiles GLOBAL PROPERTY SEXTANT_FIRMWARE_APP_${SEXTANT_FIRMWARE_APP}_PROFILES)
  message(FATAL_ERROR "SEXTANT_FIRMWARE_PROFILE=${SEXTANT_FIRMWARE_PROFILE}: ${SEXTANT_FIRMWARE_APP} has the profiles ${_profiles}")
endif()

add_library(sextant_firmware_image_choice INTERFACE)
target_compile_definitions(sextant_firmware_image_choice INTERFACE
  "SEXTANT_FIRMWARE_HEADER=\"${_app_header}\"" "SEXTANT_FIRMWARE_TYPE=${_app_type}")
target_link_libraries(sextant_firmware_image_choice INTERFACE ${_app_library} sextant_firmware)

set(_boards ${CMAKE_CURRENT_LIST_DIR}/boards)
if(SEXTANT_TARGET STREQUAL "cortex-m7")
  add_executable(sextant_firmware_mps2_an500 ${_boards}/mps2_an500/main.cpp)
  target_link_libraries(sextant_firmware_mps2_an500 PRIVATE sextant_firmware_image_choice sextant_mps2_an500_runtime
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
  add_executable(sextant_firmware_linux ${_boards}/linux_aarch64/main.cpp)
  target_link_libraries(sextant_firmware_linux PRIVATE sextant_firmware_image_choice sextant_threads sextant_warnings
                        sextant_embedded_flags)
endif()
