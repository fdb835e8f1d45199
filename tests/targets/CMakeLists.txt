# The checks on cross-built images: the symbol check (no allocator, no
# exception machinery), the size report, processor-in-the-loop runs and the
# determinism comparison across targets. The PIL tests need the host's
# `sextant` (and, for the comparison, the aarch64 image) from those presets'
# build trees: toolchain/test.sh builds the host and aarch64 presets before
# the cortex-m7 one. When one is missing the check script exits 77 and ctest
# reports the test as skipped, with what to build.
set(SEXTANT_HOST_BUILD_DIR ${PROJECT_SOURCE_DIR}/build/host-debug CACHE PATH
    "Host build whose sextant drives the PIL tests")
set(SEXTANT_AARCH64_BUILD_DIR ${PROJECT_SOURCE_DIR}/build/aarch64 CACHE PATH
    "aarch64 build whose firmware image the determinism test runs")
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(host_sextant ${SEXTANT_HOST_BUILD_DIR}/sextant)

if(SEXTANT_TARGET STREQUAL "host")
  # The host board: fault injection and the firmware application's closed loop in process.
  sextant_add_test(targets_test_sim_board_faults SOURCES test_sim_board_faults.cpp LIBS sextant_host LABELS targets)
endif()

if(SEXTANT_TARGET STREQUAL "host" AND TARGET sextant AND TARGET sextant_firmware_linux)
  # The link path without an emulator: the Linux firmware built for the host.
  add_test(NAME targets_pil_native COMMAND ${here}/pil_check.sh $<TARGET_FILE:sextant> native
           $<TARGET_FILE:sextant_firmware_linux> --seed 3 --steps 20)
  set_tests_properties(targets_pil_native PROPERTIES LABELS targets)
endif()

if(SEXTANT_TARGET STREQUAL "aarch64" AND TARGET sextant_firmware_linux)
  add_test(NAME targets_pil_aarch64 COMMAND ${here}/pil_check.sh ${host_sextant} aarch64
           $<TARGET_FILE:sextant_firmware_linux> --seed 3 --dropout 0.2 --outliers 0.05 --steps 14)
  set_tests_properties(targets_pil_aarch64 PROPERTIES LABELS targets SKIP_RETURN_CODE 77)
endif()

if(SEXTANT_TARGET STREQUAL "cortex-m7" AND TARGET sextant_firmware_mps2_an500)
  set(image $<TARGET_FILE:sextant_firmware_mps2_an500>)
  add_test(NAME targets_nm_firmware_links_no_heap COMMAND ${here}/check_no_heap.sh arm-none-eabi-nm ${image})

  # The check must be able to fail: an image that calls malloc.
  add_executable(targets_bad_image bad_image.cpp)
  target_link_libraries(targets_bad_image PRIVATE sextant_mps2_an500_runtime)
  add_test(NAME targets_nm_check_catches_malloc
           COMMAND ${here}/check_no_heap.sh arm-none-eabi-nm $<TARGET_FILE:targets_bad_image>)
  set_tests_properties(targets_nm_check_catches_malloc PROPERTIES WILL_FAIL TRUE)

  # The board timer counts instructions under qemu's -icount shift=0 (the
  # conversion sextant pil's instructions_per_plan rests on).
  add_executable(targets_icount_calibration icount_calibration.cpp)
  target_link_libraries(targets_icount_calibration PRIVATE sextant_mps2_an500_runtime sextant_hal sextant_warnings
                        sextant_embedded_flags)
  add_test(NAME targets_icount_board_timer
           COMMAND qemu-system-arm -M mps2-an500 -cpu cortex-m7 -nographic -monitor none -serial none
                   -icount shift=0,align=off -semihosting-config enable=on,target=native
                   -kernel $<TARGET_FILE:targets_icount_calibration>)

  add_test(NAME targets_size_report COMMAND ${here}/size_report.sh arm-none-eabi-size ${image}
           ${SEXTANT_MCU_RAM_BUDGET} ${SEXTANT_MCU_STACK_RESERVE})

  add_test(NAME targets_pil_mps2_an500 COMMAND ${here}/pil_check.sh ${host_sextant} mps2-an500 ${image}
           --seed 3 --dropout 0.2 --outliers 0.05 --steps 14)

  add_test(NAME targets_pil_mps2_an500_instructions COMMAND ${here}/pil_instructions_check.sh ${host_sextant} ${image})
  add_test(NAME targets_pil_mps2_an500_deadline COMMAND ${here}/pil_deadline_check.sh ${host_sextant} ${image})

  add_test(NAME targets_soak_mps2_an500 COMMAND ${here}/soak_check.sh ${host_sextant} ${image})

  add_test(NAME targets_same_actions_x86_aarch64_m7 COMMAND ${here}/compare_actions.sh ${host_sextant} beacon
           ${SEXTANT_HOST_BUILD_DIR}/sextant_firmware_linux ${SEXTANT_AARCH64_BUILD_DIR}/sextant_firmware_linux ${image}
           4 14 --dropout 0.2 --outliers 0.05)
  # A problem whose world is its model, on its application's own images
  # (firmware/images.cmake): application:problem:seeds:steps (the problem
  # `pil` flies, and how many missions of how many steps are compared;
  # precise beacon's sessions take the longest under qemu).
  foreach(entry tiger:tiger:3:12 lightdark:lightdark:3:12 lightdark2d:lightdark2d-policies:3:12
          precise_beacon:precise-beacon:2:8 rocksample:rocksample-tours:2:5 laser_tag:laser-tag:2:8)
    string(REPLACE ":" ";" entry ${entry})
    list(GET entry 0 app)
    list(GET entry 1 problem)
    list(GET entry 2 seeds)
    list(GET entry 3 steps)
    if(TARGET sextant_firmware_mps2_an500_${app})
      add_test(NAME targets_same_actions_${app}_x86_aarch64_m7 COMMAND ${here}/compare_actions.sh ${host_sextant}
               ${problem} ${SEXTANT_HOST_BUILD_DIR}/sextant_firmware_linux_${app}
               ${SEXTANT_AARCH64_BUILD_DIR}/sextant_firmware_linux_${app}
               $<TARGET_FILE:sextant_firmware_mps2_an500_${app}> ${seeds} ${steps})
      add_test(NAME targets_nm_firmware_${app}_links_no_heap
               COMMAND ${here}/check_no_heap.sh arm-none-eabi-nm $<TARGET_FILE:sextant_firmware_mps2_an500_${app}>)
      set_tests_properties(targets_same_actions_${app}_x86_aarch64_m7 targets_nm_firmware_${app}_links_no_heap
                           PROPERTIES LABELS targets)
      set_tests_properties(targets_same_actions_${app}_x86_aarch64_m7 PROPERTIES SKIP_RETURN_CODE 77)
    endif()
  endforeach()
  set_tests_properties(targets_nm_firmware_links_no_heap targets_nm_check_catches_malloc targets_icount_board_timer
                       targets_size_report
                       targets_pil_mps2_an500 targets_pil_mps2_an500_instructions targets_pil_mps2_an500_deadline
                       targets_soak_mps2_an500 targets_same_actions_x86_aarch64_m7 PROPERTIES LABELS targets)
  set_tests_properties(targets_pil_mps2_an500 targets_pil_mps2_an500_instructions targets_pil_mps2_an500_deadline
                       targets_soak_mps2_an500 targets_same_actions_x86_aarch64_m7 PROPERTIES SKIP_RETURN_CODE 77)
endif()
