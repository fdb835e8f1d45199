# Host-only suites: file formats, simulator, reports. Linked against sim_host.
file(GLOB SEXTANT_HOST_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${SEXTANT_HOST_TESTS})
  get_filename_component(stem ${source} NAME_WE)
  sextant_add_test(host_${stem} SOURCES ${source} LIBS sextant_host LABELS host)
  target_compile_definitions(host_${stem} PRIVATE SEXTANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# The readers' fuzz corpora (tests/fuzz/corpus/TARGET), replayed through each
# fuzz target's entry point as an ordinary test, so that under the host-asan
# preset they run under AddressSanitizer + UBSan (the libFuzzer build itself:
# tests/fuzz/).
foreach(reader cassandra scenario deploy_prior)
  add_executable(host_fuzz_replay_${reader} ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_${reader}.cpp
                 ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
  target_link_libraries(host_fuzz_replay_${reader} PRIVATE sextant_host sextant_warnings)
  add_test(NAME host_fuzz_replay_${reader}
           COMMAND host_fuzz_replay_${reader} ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/${reader})
  set_tests_properties(host_fuzz_replay_${reader} PROPERTIES LABELS host)
endforeach()
