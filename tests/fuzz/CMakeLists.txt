# The libFuzzer build of the link's frame decoder: a project of its own, built
# with clang (Debian's clang-14 + libclang-rt-14-dev; toolchain/bootstrap.sh
# --fuzz installs them). The main build replays the corpus as a test
# (tests/firmware/CMakeLists.txt); this one searches for new inputs:
#
#   cmake -S tests/fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++-14
#   cmake --build build/fuzz
#   mkdir -p build/fuzz/new && build/fuzz/fuzz_frame_decoder build/fuzz/new tests/fuzz/corpus -max_total_time=60
#   build/fuzz/fuzz_frame_decoder -merge=1 tests/fuzz/corpus build/fuzz/new   # keep what adds coverage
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
