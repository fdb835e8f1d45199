# firmware/: the link protocol and the mission application. Linked against
# the firmware library only (no host code), so these also run on the cross
# targets.
file(GLOB SEXTANT_FIRMWARE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${SEXTANT_FIRMWARE_TESTS})
  get_filename_component(stem ${source} NAME_WE)
  sextant_add_test(firmware_${stem} SOURCES ${source} LIBS sextant_firmware sextant_app_tiger LABELS firmware)
endforeach()

# The frame decoder's fuzz corpus, replayed through the fuzz target's entry
# point as an ordinary test (the libFuzzer build itself: tests/fuzz/).
if(SEXTANT_TARGET STREQUAL "host")
  add_executable(firmware_fuzz_corpus_replay ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_frame_decoder.cpp
                 ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
  target_link_libraries(firmware_fuzz_corpus_replay PRIVATE sextant_firmware sextant_warnings)
  add_test(NAME firmware_fuzz_corpus_replay
           COMMAND firmware_fuzz_corpus_replay ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/frame_decoder)
  set_tests_properties(firmware_fuzz_corpus_replay PROPERTIES LABELS firmware)
endif()

# The mission upload's fuzz corpus (tests/fuzz/fuzz_mission_upload.cpp), replayed the same way.
if(SEXTANT_TARGET STREQUAL "host")
  add_executable(firmware_fuzz_mission_upload_replay ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_mission_upload.cpp
                 ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
  target_link_libraries(firmware_fuzz_mission_upload_replay PRIVATE sextant_app_beacon sextant_firmware sextant_warnings)
  add_test(NAME firmware_fuzz_mission_upload_replay
           COMMAND firmware_fuzz_mission_upload_replay ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/mission_upload)
  set_tests_properties(firmware_fuzz_mission_upload_replay PROPERTIES LABELS firmware)
endif()
