# sim_host/: the host simulator (one more board), file formats, the `sextant`
# command line, reports and plots. Host-only libraries live here and nowhere else.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG QUIET)

# Source lists are explicit (a new file is added here, sorted, one per line);
# cli/main.cpp is the executable's.
set(SEXTANT_HOST_SOURCES
  cli/bench_deploy.cpp
  cli/bench_exact.cpp
  cli/bench_sparse.cpp
  cli/cli_common.cpp
  cli/cmd_bench.cpp
  cli/cmd_deploy.cpp
  cli/cmd_exact.cpp
  cli/cmd_pil.cpp
  cli/cmd_plan.cpp
  cli/cmd_problems.cpp
  cli/cmd_random_pomdp.cpp
  cli/cmd_run.cpp
  cli/commands.cpp
  cli/heap_counter.cpp
  cli/problem_beacon.cpp
  cli/problem_tabular.cpp
  cli/problem_tiger.cpp
  cli/problems.cpp
  cli/sparse_cli.cpp
  io/cassandra_lexer.cpp
  io/cassandra_reader.cpp
  io/cassandra_rewards.cpp
  io/cassandra_writer.cpp
  io/cpu_clock.cpp
  io/deploy_beacons.cpp
  io/deploy_prior.cpp
  io/deploy_session.cpp
  io/pomdp_file.cpp
  io/random_pomdp.cpp
  io/scenario.cpp
  io/text_file.cpp
  planning/exact_session.cpp
  planning/sparse_planners.cpp
  planning/tabular_setup.cpp
  report/deploy_heatmap.cpp
  report/svg_bounds.cpp
  report/svg_common.cpp
  report/svg_trajectory.cpp
  world/beacon_world.cpp
  world/faults.cpp
  world/sim_board.cpp
)

add_library(sextant_host STATIC ${SEXTANT_HOST_SOURCES})
target_include_directories(sextant_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(sextant_host PUBLIC sextant_core sextant_infospace sextant_hal sextant_firmware sextant_app_tiger
                      sextant_heap_count nlohmann_json::nlohmann_json PRIVATE sextant_warnings)
if(TARGET CLI11::CLI11)
  target_link_libraries(sextant_host PUBLIC CLI11::CLI11)
endif()

add_executable(sextant cli/main.cpp)
target_link_libraries(sextant PRIVATE sextant_host sextant_warnings)
# The binary sits at the top of the build tree, where the README says it is.
set_target_properties(sextant PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
