# The firmware images: the mission loop on each board, with the link on the
# board's byte stream, running one application's firmware profile. Which one
# is a build choice (each preset sets both; docs/targets.md):
#   SEXTANT_FIRMWARE_APP      an application that registered itself with
#                             sextant_register_firmware_app (apps/*/CMakeLists.txt)
#   SEXTANT_FIRMWARE_PROFILE  one of its profiles (e.g. mcu, default)
# Linux (the aarch64 onboard computer; also built on the host for quick PIL
# runs): stdin/stdout. Cortex-M7: UART0 of the mps2-an500.
# Those images keep their names (sextant_firmware_linux,
# sextant_firmware_mps2_an500.elf). Every other registered application gets
# an image of its own on each board, named with the application
# (sextant_firmware_linux_<app>, sextant_firmware_mps2_an500_<app>.elf), so
# that `sextant pil --problem <app>` has one: it runs the preset's profile
# when the application has one of that name, its first registered profile
# otherwise.
# (Both cache variables are declared, with their defaults, in the top-level CMakeLists.txt.)

get_property(_apps GLOBAL PROPERTY SEXTANT_FIRMWARE_APPS)
get_property(_app_library GLOBAL PROPERTY SEXTANT_FIRMWARE_APP_${SEXTANT_FIRMWARE_APP}_LIBRARY)
get_property(_app_type GLOBAL PROPERTY SEXTANT_FIRMWARE_APP_${SEXTANT_FIRMWARE_APP}_PROFILE_${SEXTANT_FIRMWARE_PROFILE})
if(NOT _app_library)
  message(FATAL_ERROR "SEXTANT_FIRMWARE_APP=${SEXTANT_FIRMWARE_APP}: no such application (registered: ${_apps})")
endif()
if(NOT _app_type)
  get_property(_profiles GLOBAL PROPERTY SEXTANT_FIRMWARE_APP_${SEXTANT_FIRMWARE_APP}_PROFILES)
  message(FATAL_ERROR "SEXTANT_FIRMWARE_PROFILE=${SEXTANT_FIRMWARE_PROFILE}: ${SEXTANT_FIRMWARE_APP} has the profiles ${_profiles}")
endif()

# The interface library `choice` that compiles a board's main.cpp for one
# application's profile (firmware/image.hpp reads the definitions).
function(sextant_add_firmware_choice choice app profile)
  get_property(library GLOBAL PROPERTY SEXTANT_FIRMWARE_APP_${app}_LIBRARY)
  get_property(header GLOBAL PROPERTY SEXTANT_FIRMWARE_APP_${app}_HEADER)
  get_property(type GLOBAL PROPERTY SEXTANT_FIRMWARE_APP_${app}_PROFILE_${profile})
  add_library(${choice} INTERFACE)
  target_compile_definitions(${choice} INTERFACE "SEXTANT_FIRMWARE_HEADER=\"${header}\"" "SEXTANT_FIRMWARE_TYPE=${type}"
                             "SEXTANT_FIRMWARE_APP_NAME=\"${app}\"")
  target_link_libraries(${choice} INTERFACE ${library} sextant_firmware)
endfunction()

# The image targets of one board for `choice`.
set(_boards ${CMAKE_CURRENT_LIST_DIR}/boards)
if(SEXTANT_TARGET STREQUAL "cortex-m7")
  # The MCU profile must fit a part with 512 KiB of RAM: the linker checks
  # .data + .bss + a 32 KiB stack reserve against it (mps2_an500.ld). The
  # stack actually used is printed when the image exits (size report test).
  set(SEXTANT_MCU_RAM_BUDGET 524288 CACHE STRING "RAM of the MCU the firmware image must fit (bytes)")
  set(SEXTANT_MCU_STACK_RESERVE 32768 CACHE STRING "Stack reserve of the firmware image (bytes)")
endif()
function(sextant_add_board_image target choice)
  if(SEXTANT_TARGET STREQUAL "cortex-m7")
    add_executable(${target} ${_boards}/mps2_an500/main.cpp)
    target_link_libraries(${target} PRIVATE ${choice} sextant_mps2_an500_runtime sextant_warnings
                          sextant_embedded_flags)
    set_target_properties(${target} PROPERTIES SUFFIX ".elf")
    target_link_options(${target} PRIVATE -Wl,--defsym=__ram_budget=${SEXTANT_MCU_RAM_BUDGET}
                        -Wl,--defsym=__stack_size=${SEXTANT_MCU_STACK_RESERVE})
    # The size report (text, data, bss) after every link.
    add_custom_command(TARGET ${target} POST_BUILD COMMAND arm-none-eabi-size $<TARGET_FILE:${target}> VERBATIM)
  else()
    add_executable(${target} ${_boards}/linux_aarch64/main.cpp)
    target_link_libraries(${target} PRIVATE ${choice} sextant_threads sextant_warnings sextant_embedded_flags)
  endif()
endfunction()

if(SEXTANT_TARGET STREQUAL "cortex-m7")
  set(_board_image sextant_firmware_mps2_an500)
else()
  set(_board_image sextant_firmware_linux)
endif()
sextant_add_firmware_choice(sextant_firmware_image_choice ${SEXTANT_FIRMWARE_APP} ${SEXTANT_FIRMWARE_PROFILE})
sextant_add_board_image(${_board_image} sextant_firmware_image_choice)
foreach(_app ${_apps})
  if(_app STREQUAL SEXTANT_FIRMWARE_APP)
    continue()
  endif()
  get_property(_app_profiles GLOBAL PROPERTY SEXTANT_FIRMWARE_APP_${_app}_PROFILES)
  if(SEXTANT_FIRMWARE_PROFILE IN_LIST _app_profiles)
    set(_app_profile ${SEXTANT_FIRMWARE_PROFILE})
  else()
    list(GET _app_profiles 0 _app_profile)
  endif()
  sextant_add_firmware_choice(sextant_firmware_image_choice_${_app} ${_app} ${_app_profile})
  sextant_add_board_image(${_board_image}_${_app} sextant_firmware_image_choice_${_app})
endforeach()
