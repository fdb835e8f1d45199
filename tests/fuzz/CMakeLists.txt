# The libFuzzer builds of the input readers: a project of its own, built with
# clang (Debian's clang-14 + libclang-rt-14-dev; toolchain/bootstrap.sh
# --fuzz installs them). One target per reader:
#   fuzz_frame_decoder  the link's frame decoder (firmware/src/link)
#   fuzz_mission_upload the mission upload: chunk staging (firmware/src/link) and
#                       the beacon mission's decoder (apps/beacon/src/mission_codec.cpp)
#   fuzz_cassandra      the Cassandra .POMDP reader (sim_host/io/cassandra_*)
#   fuzz_scenario       the beacon scenario JSON reader (apps/beacon/host/src/scenario_file.cpp)
#   fuzz_deploy_prior   the prior covariance CSV reader (sim_host/io/deploy_prior.cpp)
# The main build replays each kept corpus, tests/fuzz/corpus/TARGET, as a test
# (tests/firmware/CMakeLists.txt, tests/sim_host/CMakeLists.txt); this one
# searches for new inputs: toolchain/fuzz.sh TARGET SECONDS builds a target,
# runs it and merges what adds coverage into its corpus.
cmake_minimum_required(VERSION 3.22)
project(sextant_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz build needs clang (-DCMAKE_CXX_COMPILER=clang++-14)")
endif()

set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
add_executable(fuzz_frame_decoder fuzz_frame_decoder.cpp
  ${root}/firmware/src/link/crc16.cpp ${root}/firmware/src/link/frame.cpp ${root}/firmware/src/link/messages.cpp)
target_include_directories(fuzz_frame_decoder PRIVATE ${root}/firmware/include ${root}/hal/include ${root}/core/include)
target_compile_options(fuzz_frame_decoder PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=all -fno-exceptions -fno-rtti -Wall -Wextra -Werror)
target_link_options(fuzz_frame_decoder PRIVATE -fsanitize=fuzzer,address,undefined)

# The mission upload: embedded code, built like the frame decoder.
add_executable(fuzz_mission_upload fuzz_mission_upload.cpp
  ${root}/firmware/src/link/crc16.cpp ${root}/firmware/src/link/frame.cpp ${root}/firmware/src/link/messages.cpp
  ${root}/firmware/src/link/mission_upload.cpp ${root}/apps/beacon/src/mission_codec.cpp
  ${root}/apps/beacon/src/scenario.cpp ${root}/apps/beacon/src/beacon_model.cpp ${root}/core/src/panic.cpp)
target_include_directories(fuzz_mission_upload PRIVATE ${root}/firmware/include ${root}/hal/include
  ${root}/core/include ${root}/apps/beacon/include)
target_compile_options(fuzz_mission_upload PRIVATE -g -O1 -ffp-contract=off -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=all -fno-exceptions -fno-rtti -Wall -Wextra -Werror)
target_link_options(fuzz_mission_upload PRIVATE -fsanitize=fuzzer,address,undefined)

# The host readers: compiled here from their sources (with exceptions and
# RTTI, like sim_host) together with the few core sources they use.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG QUIET)
add_library(fuzz_readers STATIC
  ${root}/sim_host/io/cassandra_lexer.cpp ${root}/sim_host/io/cassandra_reader.cpp
  ${root}/sim_host/io/cassandra_rewards.cpp ${root}/sim_host/io/cassandra_writer.cpp
  ${root}/apps/beacon/host/src/scenario_file.cpp ${root}/sim_host/io/deploy_prior.cpp
  ${root}/sim_host/io/text_file.cpp ${root}/sim_host/io/pomdp_file.cpp
  ${root}/core/src/tabular_pomdp.cpp ${root}/core/src/panic.cpp ${root}/apps/beacon/src/scenario.cpp
  ${root}/apps/beacon/src/beacon_model.cpp)
target_include_directories(fuzz_readers PUBLIC ${root}/sim_host ${root}/sim_host/cli ${root}/core/include
  ${root}/hal/include ${root}/firmware/include ${root}/apps/beacon/include ${root}/apps/beacon/host/include)
target_link_libraries(fuzz_readers PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
if(TARGET CLI11::CLI11)
  target_link_libraries(fuzz_readers PUBLIC CLI11::CLI11)
endif()
target_compile_options(fuzz_readers PRIVATE -g -O1 -ffp-contract=off -fsanitize=fuzzer-no-link,address,undefined
  -fno-sanitize-recover=all)

foreach(reader cassandra scenario deploy_prior)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_libraries(fuzz_${reader} PRIVATE fuzz_readers)
  target_compile_options(fuzz_${reader} PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=all -Wall -Wextra -Werror)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
