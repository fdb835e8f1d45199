# sim_host/: the `sextant` command line, its planning sessions and the
# problem table (io/ and report/ are a library of their own, sim_host/io).
# Host-only libraries live here and in the applications' host/ folders.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_package(Threads REQUIRED)  # the soak benchmark's painted-stack thread

add_library(sextant_host STATIC
  cli/bench_deploy.cpp
  cli/bench_exact.cpp
  cli/bench_focused.cpp
  cli/bench_kernels.cpp
  cli/bench_merge.cpp
  cli/bench_soak.cpp
  cli/bench_sparse.cpp
  cli/bench_suite.cpp
  cli/bench_threads.cpp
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
  cli/core_ceilings.cpp
  cli/fault_flags.cpp
  cli/heap_counter.cpp
  cli/kernel_costs.cpp
  cli/painted_stack.cpp
  cli/plan_instructions.cpp
  cli/problem_beacon.cpp
  cli/problem_laser_tag.cpp
  cli/problem_lightdark.cpp
  cli/problem_lightdark2d.cpp
  cli/problem_precise_beacon.cpp
  cli/problem_tabular.cpp
  cli/problem_rocksample.cpp
  cli/problem_tiger.cpp
  cli/problems.cpp
  cli/remote_firmware.cpp
  cli/sparse_cli.cpp
  planning/exact_session.cpp
  planning/sparse_planners.cpp
  planning/planner_threads.cpp
  planning/tabular_setup.cpp)
target_include_directories(sextant_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(sextant_host PUBLIC sextant_core sextant_infospace sextant_hal sextant_firmware sextant_host_io sextant_app_tiger
                      sextant_app_rocksample
                      sextant_app_beacon_host sextant_heap_count sextant_threads nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE sextant_warnings)
# The light-dark problems (problem_lightdark.cpp).
target_link_libraries(sextant_host PUBLIC sextant_app_lightdark)
# Precise beacon navigation (problem_precise_beacon.cpp).
target_link_libraries(sextant_host PUBLIC sextant_app_precise_beacon)
# Light-dark in two dimensions (problem_lightdark2d.cpp).
target_link_libraries(sextant_host PUBLIC sextant_app_lightdark2d)
# Laser Tag (problem_laser_tag.cpp).
target_link_libraries(sextant_host PUBLIC sextant_app_laser_tag)
if(TARGET CLI11::CLI11)
  target_link_libraries(sextant_host PUBLIC CLI11::CLI11)
endif()

# The command line's files are compiled in batches of six (a unity build):
# each includes CLI11 and nlohmann-json, whose parsing and inline code took
# most of every file's compile time, once per batch instead of once per file.
# The problem files stay on their own: each defines the same helper names
# for its own problem, and the planners they instantiate dominate them.
# (lint.sh --scope all tidies the batches, build/*/sim_host/.../Unity/.)
set_target_properties(sextant_host PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
file(GLOB _problem_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/problem_*.cpp)
set_source_files_properties(${_problem_sources} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The core's rate loops: per-function targets, intrinsics and loop macros of
# their own, kept out of the other files' batches.
set_source_files_properties(cli/core_ceilings.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# Under the sanitizers, the command line's own files go without UBSan's null
# and alignment checks. Those two checks on every member access add about 60%
# to the compile time of these files, most of it in the inlined code of
# nlohmann-json and CLI11 (bench_merge.cpp's command from
# build/host-asan/compile_commands.json, timed with and without
# -fno-sanitize=null,alignment on the project's 2-core machine: 27 s and
# 17 s; either check alone saves about 4 s). ASan
# still reports any null dereference here, and the core/ and apps/ templates
# these files instantiate are built with every UBSan check in the suites of
# tests/core, tests/apps and tests/firmware.
if(SEXTANT_SANITIZE)
  target_compile_options(sextant_host PRIVATE -fno-sanitize=null,alignment)
endif()

add_executable(sextant cli/main.cpp)
target_link_libraries(sextant PRIVATE sextant_host sextant_warnings)
# The binary sits at the top of the build tree, where the README says it is.
set_target_properties(sextant PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
