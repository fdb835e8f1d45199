# Beacon navigation (docs/beacon-mission.md; the paper's Experiment 3): the
# model, the scenario, the reading and its gate, the mission adapter and the
# firmware profiles. Embedded flags: the images run it.
add_library(sextant_app_beacon STATIC
  src/beacon_model.cpp
  src/mission_codec.cpp
  src/reading.cpp
  src/reading_gate.cpp
  src/scenario.cpp)
target_include_directories(sextant_app_beacon PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sextant_app_beacon PUBLIC sextant_core sextant_firmware
                      PRIVATE sextant_warnings sextant_embedded_flags)
sextant_register_firmware_app(beacon
  LIBRARY sextant_app_beacon
  HEADER "sextant/beacon/firmware_profiles.hpp"
  PROFILES mcu=sextant::beacon::McuFirmware default=sextant::beacon::DefaultFirmware
           mcu-sweep=sextant::beacon::McuSweepFirmware)
# The mcu-sweep profile's planner settings (firmware_profiles.hpp): an image
# built with SEXTANT_FIRMWARE_PROFILE=mcu-sweep measures one MCU configuration.
set(SEXTANT_MCU_SWEEP_DEPTH 3 CACHE STRING "mcu-sweep profile: planner depth d (1-3)")
set(SEXTANT_MCU_SWEEP_OBS_SAMPLES 11 CACHE STRING "mcu-sweep profile: observation samples C (1-16)")
set(SEXTANT_MCU_SWEEP_PARTICLES 28 CACHE STRING "mcu-sweep profile: tree particles N (1-32)")
set(SEXTANT_MCU_SWEEP_FILTER_PARTICLES 50 CACHE STRING "mcu-sweep profile: filter particles (1-100)")
set(SEXTANT_MCU_SWEEP_ITERATIONS 50 CACHE STRING "mcu-sweep profile: planner iteration budget (0-200)")
set(SEXTANT_MCU_SWEEP_LEAF_EXPECTATION 0 CACHE STRING "mcu-sweep profile: leaf expectation (0 or 1)")
target_compile_definitions(sextant_app_beacon PUBLIC SEXTANT_MCU_SWEEP_DEPTH=${SEXTANT_MCU_SWEEP_DEPTH}
                           SEXTANT_MCU_SWEEP_OBS_SAMPLES=${SEXTANT_MCU_SWEEP_OBS_SAMPLES}
                           SEXTANT_MCU_SWEEP_PARTICLES=${SEXTANT_MCU_SWEEP_PARTICLES}
                           SEXTANT_MCU_SWEEP_FILTER_PARTICLES=${SEXTANT_MCU_SWEEP_FILTER_PARTICLES}
                           SEXTANT_MCU_SWEEP_ITERATIONS=${SEXTANT_MCU_SWEEP_ITERATIONS}
                           SEXTANT_MCU_SWEEP_LEAF_EXPECTATION=${SEXTANT_MCU_SWEEP_LEAF_EXPECTATION})

# The host side: scenario files, the simulated world and sensor faults, the
# in-process firmware on a simulated board, the trajectory plot.
if(SEXTANT_TARGET STREQUAL "host")
  find_package(nlohmann_json 3 REQUIRED)
  add_library(sextant_app_beacon_host STATIC
    host/src/faults.cpp
    host/src/scenario_file.cpp
    host/src/sim_board.cpp
    host/src/trajectory_svg.cpp
    host/src/world.cpp)
  target_include_directories(sextant_app_beacon_host PUBLIC host/include)
  target_link_libraries(sextant_app_beacon_host PUBLIC sextant_app_beacon sextant_host_io nlohmann_json::nlohmann_json
                        PRIVATE sextant_warnings)
endif()
