# firmware/: the generic mission loop (sense -> gate -> filter -> plan -> act ->
# report) written against hal/ and core/, the link, and one folder per board.
# The images (firmware/images.cmake) are made after apps/, which supply them.
add_library(sextant_firmware STATIC
  src/link/crc16.cpp
  src/link/frame.cpp
  src/link/link_board.cpp
  src/link/messages.cpp
  src/link/mission_upload.cpp
  src/mission/mission_config.cpp)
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


# The Linux boards' executor: a fixed pool of worker threads (pthreads), made
# before planning (firmware/threads). Not built for the MCU, whose boards run
# the planners' tasks serially.
if(SEXTANT_TARGET STREQUAL "host" OR SEXTANT_TARGET STREQUAL "aarch64")
  find_package(Threads REQUIRED)
  add_library(sextant_threads STATIC threads/src/thread_pool.cpp)
  target_include_directories(sextant_threads PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/threads/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(sextant_threads PUBLIC sextant_core Threads::Threads
                        PRIVATE sextant_warnings sextant_embedded_flags)
endif()
