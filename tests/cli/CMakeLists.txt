# End-to-end tests of the `sextant` command line (docs/cli.md is the
# contract: exit codes 0/1/2/3, one JSON object on stdout with --json).
#
# Conventions (add a test = add a file here, then re-run cmake configure):
#
# * tests/cli/test_<name>.sh -> ctest test `cli_<name>`, run as
#       bash test_<name>.sh /path/to/sextant
#   with the environment variable SEXTANT_SOURCE_DIR set to the repository
#   root (for examples/ and tests/data/), from this folder's build directory.
#   Exit status 0 = pass; print what went wrong on stderr otherwise.
#   `source "$(dirname "$0")/lib.sh"` gives the common helpers (a scratch
#   directory removed on exit, run_sextant/expect_exit/expect_contains/fail).
#
# * tests/cli/test_<name>.cpp -> a doctest binary `cli_<name>` linked with
#   sextant_host, with SEXTANT_BINARY (the path of the built `sextant`) and
#   SEXTANT_SOURCE_DIR as compile definitions: for checks that need the C++
#   side, e.g. parsing the command's output back with the library.
#
# Every test gets the label `cli` (ctest -L cli) and a 300 s timeout.
if(NOT TARGET sextant)
  return()  # cross builds have no command line
endif()

file(GLOB SEXTANT_CLI_SHELL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.sh)
foreach(script ${SEXTANT_CLI_SHELL_TESTS})
  get_filename_component(stem ${script} NAME_WE)
  add_test(NAME cli_${stem} COMMAND bash ${script} $<TARGET_FILE:sextant>
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_${stem} PROPERTIES LABELS cli TIMEOUT 300
                       ENVIRONMENT "SEXTANT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()

# Three runs of a benchmark in a Debug build: more than the usual 300 s on a loaded machine.
if(TEST cli_test_bench_shards)
  set_tests_properties(cli_test_bench_shards PROPERTIES TIMEOUT 900)
endif()

file(GLOB SEXTANT_CLI_CXX_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${SEXTANT_CLI_CXX_TESTS})
  get_filename_component(stem ${source} NAME_WE)
  sextant_add_test(cli_${stem} SOURCES ${source} LIBS sextant_host LABELS cli)
  target_compile_definitions(cli_${stem} PRIVATE SEXTANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SEXTANT_BINARY="$<TARGET_FILE:sextant>")
  add_dependencies(cli_${stem} sextant)
  set_tests_properties(cli_${stem} PROPERTIES TIMEOUT 300)
endforeach()
